// The labeling function L(x) and its change points along segments.
#include "compiler/world/labeling.h"

#include <gtest/gtest.h>

#include <random>

#include "compiler/ltl/formula.h"
#include "tests/world/world_test_util.h"

namespace vrpc::world {
namespace {

using ltl::Formula;
using testing::map_from_text;
using testing::shipped_map;

Formula ap(const char* n) {
  return Formula::ap(n);
}

class HospitalLabels : public ::testing::Test {
 protected:
  HospitalLabels()
      : world(shipped_map("hospital")),
        props{ap("A"),
              ap("B"),
              ap("C"),
              ap("D"),
              ap("nurse"),
              Formula::object("nurse", ap("A")),
              Formula::object("doctor", Formula::Or(ap("B"), ap("C"))),
              ap("doctor"),
              ap("can")},
        labeling(world, props) {}

  Label bits(std::initializer_list<Formula> fs) const {
    Label l = 0;
    for (Formula f : fs) l |= labeling.mask_of(f);
    return l;
  }

  World world;
  std::vector<Formula> props;
  Labeling labeling;
};

TEST_F(HospitalLabels, RegionsAndObjectsAtHandPickedPoints) {
  // In room A, away from the nurse (at (3, 6), radius 1).
  EXPECT_EQ(labeling.label_at({1.0, 4.0}), bits({ap("A")}));
  // Next to the nurse: nurse and nurse^{A}.
  EXPECT_EQ(labeling.label_at({3.5, 6.5}), bits({ap("A"), ap("nurse"), props[5]}));
  // Near the doctor in B: doctor^{B | C} and doctor.
  EXPECT_EQ(labeling.label_at({9.0, 7.2}), bits({ap("B"), props[6], ap("doctor")}));
  // Near the can b in the corridor.
  EXPECT_EQ(labeling.label_at({12.5, 1.2}), bits({ap("D"), ap("can")}));
  // On the boundary between A and D (closed regions): both.
  EXPECT_EQ(labeling.label_at({3.0, 3.0}), bits({ap("A"), ap("D")}));
  // Exactly at the interaction radius: closed disc.
  EXPECT_EQ(labeling.label_at({4.0, 6.0}), bits({ap("A"), ap("nurse"), props[5]}));
}

TEST_F(HospitalLabels, BindingIsEvaluatedAtTheInstance) {
  Map m = shipped_map("hospital");
  // Move the doctor into room A: doctor holds, doctor^{B | C} does not.
  for (ObjectInstance& o : m.objects)
    if (o.id == "doctor_1") o.position = {4.5, 4.5};
  World w(std::move(m));
  Labeling l(w, props);
  Label at = l.label_at({4.5, 4.8});
  EXPECT_TRUE(at & l.mask_of(ap("doctor")));
  EXPECT_FALSE(at & l.mask_of(props[6]));
  // doctor^{!B} holds there.
  Labeling neg(w, {Formula::object("doctor", Formula::Not(ap("B")))});
  EXPECT_EQ(neg.label_at({4.5, 4.8}), Label{1});
  EXPECT_EQ(neg.label_at({9.0, 6.5}), Label{0});
}

TEST_F(HospitalLabels, UnknownNamesAreReported) {
  try {
    Labeling(world, {ap("room_d")});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "no region or object class named 'room_d'; regions are A, B, C, D; classes are "
              "nurse (1), doctor (1), can (1)");
  }
  try {
    Labeling(world, {Formula::object("doctor", ap("room_b"))});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "in binding 'room_b': no region named 'room_b'; regions are A, B, C, D");
  }
  try {
    Labeling(world, {Formula::object("docter", ap("B"))});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "no object class named 'docter'; classes are nurse (1), doctor (1), can (1); did "
              "you mean 'doctor'?");
  }
  EXPECT_THROW(Labeling(world, {Formula::F(ap("A"))}), std::invalid_argument);
  std::vector<Formula> many;
  for (int i = 0; i < 65; ++i) many.push_back(ap("A"));
  EXPECT_THROW(Labeling(world, many), std::invalid_argument);
}

TEST_F(HospitalLabels, ChangesThroughADoorAndIntoTheNurseCircle) {
  // From the corridor up through A's door (x 2.4..3.6 at y = 3) to the nurse.
  std::vector<LabelChange> ch = labeling.label_changes({3.0, 1.0}, {3.0, 6.0});
  ASSERT_EQ(ch.size(), 3u);
  EXPECT_EQ(ch[0].t, 0.0);
  EXPECT_EQ(ch[0].label, bits({ap("D")}));
  EXPECT_NEAR(ch[1].t, 0.4, 1e-12);  // y = 3
  EXPECT_EQ(ch[1].label, bits({ap("A")}));
  EXPECT_NEAR(ch[2].t, 0.8, 1e-12);  // y = 5: the nurse's circle
  EXPECT_EQ(ch[2].label, bits({ap("A"), ap("nurse"), props[5]}));
  // A segment inside one label has one piece; a zero-length one too.
  EXPECT_EQ(labeling.label_changes({1, 4}, {2, 5}).size(), 1u);
  EXPECT_EQ(labeling.label_changes({1, 4}, {1, 4}).size(), 1u);
  // Tangent to the nurse's circle: touching it at one point is no change.
  EXPECT_EQ(labeling.label_changes({1.0, 7.0}, {5.0, 7.0}).size(), 1u);
}

// A map with overlapping, non-convex regions and many interaction circles.
const char* kBusyMap = R"(format: vrpc-map
version: 1
bounds: {min: [0, 0], max: [10, 10]}
regions:
  - {name: A, polygon: [[1, 1], [6, 1], [6, 3], [3, 3], [3, 7], [1, 7]]}
  - {name: B, polygon: [[2, 2], [8, 2], [5, 9]]}
  - {name: C, polygon: [[0, 5], [10, 5], [10, 6], [0, 6]]}
  - {name: D, polygon: [[7, 6], [9, 7], [8, 9], [6, 8.5], [7.5, 7.5]]}
objects:
  - {class: human, id: h1, position: [2, 2], radius: 1.0}
  - {class: human, id: h2, position: [5, 5], radius: 1.5}
  - {class: human, id: h3, position: [8, 8], radius: 0.7}
  - {class: water, id: w1, position: [4, 6], radius: 0.5}
  - {class: water, id: w2, position: [6, 2.5], radius: 2.0}
  - {class: bag, id: b1, position: [7.5, 7.8], radius: 0.6}
start: {x: 9.5, y: 0.5}
)";

TEST(LabelChanges, AgreeWithDenseSamplingOnRandomSegments) {
  World w(map_from_text(kBusyMap));
  std::vector<Formula> props = {
      ap("A"),
      ap("B"),
      ap("C"),
      ap("D"),
      ap("human"),
      ap("water"),
      ap("bag"),
      Formula::object("human", Formula::Or(ap("B"), ap("A"))),
      Formula::object("water", Formula::And(ap("B"), Formula::Not(ap("A")))),
      Formula::object("bag", ap("D")),
  };
  Labeling l(w, props);
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> coord(-0.5, 10.5);
  int pieces = 0, changes_seen = 0;
  for (int seg = 0; seg < 400; ++seg) {
    Point a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    std::vector<LabelChange> ch = l.label_changes(a, b);
    ASSERT_FALSE(ch.empty());
    ASSERT_EQ(ch[0].t, 0.0);
    for (std::size_t i = 1; i < ch.size(); ++i) {
      ASSERT_GT(ch[i].t, ch[i - 1].t);
      ASSERT_LT(ch[i].t, 1.0);
      ASSERT_NE(ch[i].label, ch[i - 1].label) << "unmerged pieces";
    }
    changes_seen += static_cast<int>(ch.size()) - 1;
    // Dense sampling: every sample away from a change point has its piece's label.
    const int n = 2000;
    std::size_t piece = 0;
    for (int k = 0; k <= n; ++k) {
      double t = static_cast<double>(k) / n;
      while (piece + 1 < ch.size() && ch[piece + 1].t <= t) ++piece;
      double gap = std::abs(t - ch[piece].t);
      if (piece + 1 < ch.size()) gap = std::min(gap, std::abs(ch[piece + 1].t - t));
      if (piece > 0 && gap < 1e-9) continue;  // on a boundary
      ASSERT_EQ(l.label_at(lerp(a, b, t)), ch[piece].label)
          << "segment " << seg << " t=" << t << " piece " << piece;
    }
    pieces += static_cast<int>(ch.size());
  }
  // The test must actually cross boundaries.
  EXPECT_GT(changes_seen, 1000);
  EXPECT_GT(pieces, 1400);
}

TEST(LabelSampling, SampleWhereAPropositionHolds) {
  World w(shipped_map("hospital"));
  std::vector<Formula> props = {ap("A"), Formula::object("doctor", Formula::Or(ap("B"), ap("C"))),
                                Formula::object("doctor", ap("A")), ap("can")};
  Labeling l(w, props);
  EXPECT_EQ(l.region_of(0)->name, "A");
  EXPECT_EQ(l.instances_of(1).size(), 1u);
  EXPECT_TRUE(l.instances_of(2).empty());
  std::mt19937_64 rng(5);
  for (std::size_t i : {0u, 1u, 3u})
    for (int k = 0; k < 100; ++k) {
      std::optional<Point> p = l.sample_where(i, rng);
      ASSERT_TRUE(p) << i;
      EXPECT_TRUE(w.is_free(*p));
      EXPECT_TRUE(l.label_at(*p) & (Label{1} << i)) << i;
    }
  // doctor^{A}: no doctor stands in A.
  EXPECT_FALSE(l.sample_where(2, rng));
}

}  // namespace
}  // namespace vrpc::world
