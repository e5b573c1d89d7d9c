#include "runtime/perception/tracker.h"

#include <gtest/gtest.h>

#include <random>

namespace vrpc::perception {
namespace {

TEST(Tracker, KeepsIdsThroughAShortMiss) {
  Tracker tr;
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 0.03);
  int person = 0, can = 0;
  for (int i = 0; i < 40; ++i) {
    const double t = 0.1 * i;
    std::vector<TrackMeasurement> ms;
    // The person walks at 0.8 m/s along x; frames 15..22 miss him (0.8 s).
    const bool person_seen = i < 15 || i > 22;
    if (person_seen) ms.push_back({"person", {1 + 0.8 * t + n(rng), 2 + n(rng), 1.0}});
    ms.push_back({"can", {3 + n(rng), 0 + n(rng), 0.1}});
    const auto ids = tr.update(t, ms);
    ASSERT_EQ(ids.size(), ms.size());
    if (i == 0) {
      person = ids[0];
      can = ids[1];
      EXPECT_NE(person, can);
    } else {
      if (person_seen) {
        EXPECT_EQ(ids[0], person) << "frame " << i;
      }
      EXPECT_EQ(ids.back(), can) << "frame " << i;
    }
  }
  EXPECT_EQ(tr.tracks().size(), 2u);
  ASSERT_NE(tr.find(person), nullptr);
  EXPECT_TRUE(tr.find(person)->drift.state().moving);
  EXPECT_FALSE(tr.find(can)->drift.state().moving);
}

TEST(Tracker, ClassGateAndDistanceGate) {
  Tracker tr;
  const auto a = tr.update(0, {{"can", {0, 0, 0}}, {"bottle", {0.05, 0, 0}}});
  // The can moves onto the bottle's spot; the classes keep them apart.
  const auto b = tr.update(0.1, {{"bottle", {0.05, 0, 0}}, {"can", {0.06, 0, 0}}});
  EXPECT_EQ(b[0], a[1]);
  EXPECT_EQ(b[1], a[0]);
  // A can beyond the gate is a new track.
  const auto c = tr.update(0.2, {{"can", {3, 0, 0}}});
  EXPECT_NE(c[0], a[0]);
  EXPECT_NE(c[0], a[1]);
}

TEST(Tracker, NearestMeasurementWinsAndTracksExpire) {
  TrackerConfig cfg;
  cfg.max_unseen = 1.0;
  Tracker tr(cfg);
  const int id = tr.update(0, {{"can", {0, 0, 0}}})[0];
  const auto ids = tr.update(0.1, {{"can", {0.5, 0, 0}}, {"can", {0.1, 0, 0}}});
  EXPECT_EQ(ids[1], id);
  EXPECT_NE(ids[0], id);
  tr.update(0.5, {{"can", {0.1, 0, 0}}});
  EXPECT_EQ(tr.tracks().size(), 2u);  // the other one unseen for 0.4 s
  tr.update(1.7, {});
  EXPECT_TRUE(tr.tracks().empty());
  // Ids are never reused.
  EXPECT_GT(tr.update(1.8, {{"can", {0, 0, 0}}})[0], ids[0]);
}

}  // namespace
}  // namespace vrpc::perception
