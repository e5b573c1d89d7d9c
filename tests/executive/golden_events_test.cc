// Golden tests of the runtime's outcomes and of the log events issue 17 added
// (`switch`, `shield`, `explore` / `searched` with the coverage seen,
// `research`, `blocked` with its cause, the outcome's `cause` and
// `shield_interventions`). Each case runs one mission in one world on the
// kinematic backend (deterministic) and compares a canonical digest of its
// event log, the executed word and the semantic events with their key
// fields, with tests/executive/golden/<case>.events.
//
// After a deliberate change of behaviour, rewrite the expectations with
//   VRPC_UPDATE_GOLDEN=1 build/bin/test_executive --gtest_filter='GoldenEvents.*'
// and review the diff like code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures.h"
#include "runtime/backends/kinematic_backend.h"
#include "runtime/backends/scenario_loader.h"
#include "runtime/executive/executive.h"

namespace vrpc::executive {
namespace {

using nlohmann::json;

std::string scenario_path(const std::string& name) {
  return std::string(VRPC_SOURCE_DIR) + "/examples/scenarios/" + name + ".yaml";
}

/// A base that does not go quite where it is told: every commanded velocity
/// is turned by `angle` (a tracking error, as of a legged base on a slope),
/// and its envelope declares a tracking margin that covers the drift. The
/// shield must keep the task with it.
class DriftingBackend : public backends::Backend {
 public:
  DriftingBackend(const backends::Scenario& sc, double angle, double margin)
      : inner_(sc), angle_(angle), margin_(margin) {}
  std::string name() const override { return inner_.name(); }
  double time() const override { return inner_.time(); }
  world::Pose2 pose() const override { return inner_.pose(); }
  void command(const backends::VelocityCommand& cmd) override {
    backends::VelocityCommand c = cmd;
    const double cs = std::cos(angle_), sn = std::sin(angle_);
    c.vx = cs * cmd.vx - sn * cmd.vy;
    c.vy = sn * cmd.vx + cs * cmd.vy;
    inner_.command(c);
  }
  void request_gait(control::GaitKind g) override { inner_.request_gait(g); }
  control::GaitKind gait() const override { return inner_.gait(); }
  backends::StepStatus step(double dt) override { return inner_.step(dt); }
  std::optional<perception::Frame> capture() override { return inner_.capture(); }
  backends::MotionEnvelope envelope() const override {
    backends::MotionEnvelope e = inner_.envelope();
    e.margin = margin_;
    return e;
  }
  std::vector<backends::TrueInstance> truth() const override { return inner_.truth(); }

 private:
  backends::KinematicBackend inner_;
  double angle_, margin_;
};

std::string num(double v) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << (std::abs(v) < 0.05 ? 0.0 : v);
  return s.str();
}

std::string field(const json& e, const std::string& key) {
  if (!e.contains(key)) return "-";
  const json& v = e[key];
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return num(v.get<double>());
  if (v.is_array() && v.size() == 2 && v[0].is_number()) return "(" + num(v[0]) + ", " + num(v[1]) + ")";
  return v.dump();
}

/// The digest: one line per event of the kinds that carry the semantics.
std::string digest(const std::vector<json>& events) {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> kinds = {
      {"label", {"label", "q"}},
      {"transition", {"from", "to", "label", "planned"}},
      {"switch", {"from", "to", "reason"}},
      {"shield", {"letter", "action"}},
      {"declined", {"from", "label"}},
      {"rebind", {"rule", "from", "to"}},
      {"explore", {"region", "viewpoint", "seen"}},
      {"searched", {"region", "coverage", "viewpoints"}},
      {"research", {"regions", "reason"}},
      {"blocked", {"cause"}},
      {"cycle", {"cycles"}},
      {"outcome",
       {"outcome", "reason", "cause", "cycles", "accepting_visits", "final_state", "shield_interventions"}},
  };
  std::ostringstream out;
  std::string last_shield;
  for (const json& e : events) {
    const std::string type = e.value("type", "");
    for (const auto& [kind, keys] : kinds) {
      if (kind != type) continue;
      std::ostringstream line;
      line << type;
      for (const std::string& k : keys) line << " " << k << "=" << field(e, k);
      // A shield that holds the robot logs once a second; one line per episode.
      if (type == "shield") {
        if (line.str() == last_shield) break;
        last_shield = line.str();
      } else {
        last_shield.clear();
      }
      out << line.str() << "\n";
      break;
    }
  }
  return out.str();
}

/// Runs `bundle` in `sc` on `backend` and compares the digest with
/// golden/<name>.events (rewrites it under VRPC_UPDATE_GOLDEN=1). Returns
/// the log's events.
std::vector<json> check_golden(const std::string& name, const std::string& bundle,
                               const backends::Scenario& sc, backends::Backend& backend) {
  MissionModel m = testing::model_at(bundle, sc.map_path);
  EventLog log(std::string(VRPC_BINARY_DIR) + "/test_golden_" + name + ".jsonl");
  log.set_keep(true);
  RunOptions opt;
  opt.cycles = 1;
  opt.time_limit = sc.time_limit;
  Executive ex(m, backend, log, opt);
  ex.run();
  const std::string got = digest(log.events());
  const std::string path = std::string(VRPC_SOURCE_DIR) + "/tests/executive/golden/" + name + ".events";
  if (const char* u = std::getenv("VRPC_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    std::ofstream(path) << got;
    return log.events();
  }
  std::ifstream f(path);
  EXPECT_TRUE(f.good()) << "no golden file " << path << " (VRPC_UPDATE_GOLDEN=1 writes it)";
  std::stringstream want;
  want << f.rdbuf();
  EXPECT_EQ(got, want.str()) << "the event digest of '" << name << "' changed (" << path << ")";
  return log.events();
}

bool has(const std::vector<json>& events, const std::string& type) {
  for (const json& e : events)
    if (e.value("type", "") == type) return true;
  return false;
}

TEST(GoldenEvents, ForbiddenRoomPatrolCompletes) {
  // G F A & G F C & G !B in the world as the hospital map says.
  backends::Scenario sc = backends::load_scenario_or_throw(scenario_path("hospital_paper"));
  const std::string b = testing::bundle_for_task("shield_gb", "G F A & G F C & G !B", testing::map_of("hospital"));
  backends::KinematicBackend backend(sc);
  check_golden("forbidden_room_patrol", b, sc, backend);
}

TEST(GoldenEvents, ARoomHeldForeverCompletesWhereItStands) {
  backends::Scenario sc = backends::load_scenario_or_throw(scenario_path("hospital_paper"));
  const std::string b = testing::bundle_for_task("reach_c", "F C & G !B", testing::map_of("hospital"));
  backends::KinematicBackend backend(sc);
  check_golden("room_held_forever", b, sc, backend);
}

TEST(GoldenEvents, TheDoctorInAForbiddenRoomIsInfeasible) {
  // The doctor is in C and C is forbidden: the robot searches where it may,
  // thoroughly, and ends infeasible without entering C.
  backends::Scenario sc = backends::load_scenario_or_throw(scenario_path("hospital_paper"));
  const std::string b =
      testing::bundle_for_task("doctor_not_c", "G F nurse^{A} & G F doctor & G !C", testing::map_of("hospital"));
  backends::KinematicBackend backend(sc);
  std::vector<json> ev = check_golden("doctor_in_forbidden_room", b, sc, backend);
  EXPECT_TRUE(has(ev, "searched"));
}

TEST(GoldenEvents, ADriftingBaseStillKeepsAForbiddenRoom) {
  // Every command turned by 0.35 rad, a declared tracking margin of 0.15 m
  // (as the MuJoCo base's): routes keep the margin from B, the run completes
  // and never reads B.
  backends::Scenario sc = backends::load_scenario_or_throw(scenario_path("hospital_paper"));
  const std::string b = testing::bundle_for_task("shield_gb", "G F A & G F C & G !B", testing::map_of("hospital"));
  DriftingBackend backend(sc, 0.35, 0.15);
  std::vector<json> ev = check_golden("drifting_base", b, sc, backend);
  for (const json& e : ev)
    if (e.value("type", "") == "label") EXPECT_EQ(e["label"].get<std::string>().find('B'), std::string::npos);
}

TEST(GoldenEvents, TheShieldKeepsAwayFromAWalkingNurse) {
  // G !nurse: never within a nurse's disc (1 m on the hospital map); a nurse
  // walks the corridor back and forth. The shield refuses the commands that
  // would close in on her; a violation, if any, is hers (cause world).
  const std::string dir = std::string(VRPC_BINARY_DIR) + "/test_golden_nurse";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir + "/world.yaml");
    f << "format: vrpc-scenario\nversion: 1\nname: hospital_nurse_walking\nmap: " << testing::map_of("hospital")
      << "\nseed: 3\ntime_limit: 600\nobjects:\n"
         "  - id: walker\n    class: nurse\n    position: [15.5, 2.0]\n"
         "    route: {waypoints: [{at: [2.5, 2.0], pause: 3.0}, {at: [15.5, 2.0], pause: 3.0}], speed: 0.6, mode: loop}\n";
  }
  backends::Scenario sc = backends::load_scenario_or_throw(dir + "/world.yaml");
  const std::string b =
      testing::bundle_for_task("avoid_nurse", "G F A & G F C & G !nurse", testing::map_of("hospital"));
  backends::KinematicBackend backend(sc);
  std::vector<json> ev = check_golden("walking_nurse", b, sc, backend);
  EXPECT_TRUE(has(ev, "shield"));
  for (const json& e : ev)
    if (e.value("type", "") == "outcome" && e.value("outcome", "") == "violated") EXPECT_EQ(e["cause"], "world");
}

}  // namespace
}  // namespace vrpc::executive
