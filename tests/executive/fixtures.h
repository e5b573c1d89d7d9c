// Shared by the executive tests: bundles of the paper's missions, compiled
// once per process with a fixed seed.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "compiler/bundle/bundle.h"
#include "compiler/pipeline/compile.h"
#include "runtime/executive/mission_model.h"

namespace vrpc::executive::testing {

/// Compiles specs/<name>.mission into a bundle under the build tree and
/// returns its path (cached per process).
inline std::string bundle_of(const std::string& name) {
  std::string out = std::string(VRPC_BINARY_DIR) + "/test_executive_" + name + ".bundle.json";
  static std::vector<std::string> done;
  if (std::find(done.begin(), done.end(), name) != done.end()) return out;
  pipeline::CompileOptions o;
  o.spec_path = std::string(VRPC_SOURCE_DIR) + "/specs/" + name + ".mission";
  planner::set_param(o.params, "seed", 7);
  o.termination = {4000, 5.0};
  pipeline::CompileResult r = pipeline::compile(o);
  EXPECT_EQ(r.outcome, pipeline::Outcome::kBundle) << render_to_string(r.diags);
  bundle::write_bundle(out, *r.bundle);
  done.push_back(name);
  return out;
}

/// The map path of a shipped map.
inline std::string map_of(const std::string& name) {
  return std::string(VRPC_SOURCE_DIR) + "/maps/" + name + ".yaml";
}

/// Loads the mission model of specs/<name>.mission (fails the test on errors).
inline MissionModel model_of(const std::string& name) {
  Diagnostics d;
  std::optional<MissionModel> m = MissionModel::load(bundle_of(name), map_of(name), d);
  EXPECT_TRUE(m.has_value()) << render_to_string(d);
  return std::move(*m);
}

/// Compiles a mission with task `task` on the map at `map_path` into a bundle
/// under the build tree named after `name` (cached per process) and returns
/// its path; fails the test when there is no plan.
inline std::string bundle_for_task(const std::string& name, const std::string& task,
                                   const std::string& map_path) {
  static std::vector<std::string> done;
  std::string out = std::string(VRPC_BINARY_DIR) + "/test_executive_task_" + name + ".bundle.json";
  if (std::find(done.begin(), done.end(), name) != done.end()) return out;
  std::string spec = std::string(VRPC_BINARY_DIR) + "/test_executive_task_" + name + ".mission";
  {
    std::ofstream f(spec);
    f << "mission " << name << "\nmap \"" << map_path << "\"\ntask " << task << "\n";
  }
  pipeline::CompileOptions o;
  o.spec_path = spec;
  planner::set_param(o.params, "seed", 7);
  o.termination = {6000, 10.0};
  pipeline::CompileResult r = pipeline::compile(o);
  EXPECT_EQ(r.outcome, pipeline::Outcome::kBundle) << task << ": " << r.explanation << "\n"
                                                   << render_to_string(r.diags);
  if (r.bundle) bundle::write_bundle(out, *r.bundle);
  done.push_back(name);
  return out;
}

/// Loads the mission model of a bundle (fails the test on errors).
inline MissionModel model_at(const std::string& bundle_path, const std::string& map_path = "") {
  Diagnostics d;
  std::optional<MissionModel> m = MissionModel::load(bundle_path, map_path, d);
  EXPECT_TRUE(m.has_value()) << render_to_string(d);
  return std::move(*m);
}

}  // namespace vrpc::executive::testing
