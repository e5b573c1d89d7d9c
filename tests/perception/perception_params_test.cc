#include "runtime/perception/perception_params.h"

#include <gtest/gtest.h>

#include <functional>
#include <set>

namespace vrpc::perception {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PerceptionParams, DefaultsAreValidAndNamesUnique) {
  EXPECT_NO_THROW(validate(PerceptionConfig{}));
  std::set<std::string> names;
  const PerceptionConfig defaults;
  for (const auto& s : perception_param_specs()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    const double v = s.get(defaults);
    EXPECT_GE(v, s.min) << s.name;
    EXPECT_LE(v, s.max) << s.name;
  }
  EXPECT_GE(names.size(), 30u);
}

TEST(PerceptionParams, SetByNameAndAssignment) {
  PerceptionConfig c;
  set_param(c, "dbscan.eps", 0.08);
  EXPECT_EQ(c.dbscan.eps, 0.08);
  set_param(c, "world.missing_after=7");
  EXPECT_EQ(c.world.missing_after, 7);
  set_param(c, "drift.speed_threshold=0.4");
  EXPECT_EQ(c.tracker.drift.speed_threshold, 0.4);
}

TEST(PerceptionParams, ErrorsNameTheValueAndTheChoices) {
  PerceptionConfig c;
  EXPECT_NE(error_of([&] { set_param(c, "dbscan.epsilon", 1); })
                .find("no perception parameter named 'dbscan.epsilon'; parameters are "
                      "lifting.floor_z, "),
            std::string::npos);
  EXPECT_EQ(error_of([&] { set_param(c, "dbscan.eps", -1); }),
            "perception parameter dbscan.eps = -1 is out of range: in [0.0001, 5]");
  EXPECT_EQ(error_of([&] { set_param(c, "dbscan.min_pts", 2.5); }),
            "perception parameter dbscan.min_pts = 2.5 is out of range: a whole number in [1, "
            "100000]");
  EXPECT_EQ(error_of([&] { set_param(c, "min_score=high"); }),
            "perception parameter min_score: 'high' is not a number");
  EXPECT_EQ(error_of([&] { set_param(c, "min_score"); }),
            "perception parameter 'min_score' is not of the form name=value");
  PerceptionConfig bad;
  bad.cylinder.radius = 0;
  EXPECT_EQ(error_of([&] { Perception p(bad); }),
            "perception parameter cylinder.radius = 0 is out of range: in [0.01, 5]");
  bad = {};
  bad.cylinder.fine_step = 0.1;
  EXPECT_NE(error_of([&] { validate(bad); }).find("larger than cylinder.coarse_step"),
            std::string::npos);
}

}  // namespace
}  // namespace vrpc::perception
