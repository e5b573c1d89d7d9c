// Helpers shared by the world tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "compiler/world/map_loader.h"
#include "compiler/world/world.h"

namespace vrpc::world::testing {

/// Loads maps/<name>.yaml of the source tree; fails the test on any diagnostic.
inline Map shipped_map(const std::string& name) {
  MapParse r = load_map_file(std::string(VRPC_SOURCE_DIR) + "/maps/" + name + ".yaml");
  EXPECT_TRUE(r.diags.empty()) << render_to_string(r.diags);
  if (!r.map) throw std::runtime_error("map " + name + " did not load");
  return std::move(*r.map);
}

/// Loads a map from YAML text; fails the test on any error.
inline Map map_from_text(const std::string& text) {
  MapParse r = load_map(std::make_shared<SourceFile>("<test>", text));
  EXPECT_FALSE(r.diags.has_errors()) << render_to_string(r.diags);
  if (!r.map) throw std::runtime_error("test map did not load");
  return std::move(*r.map);
}

}  // namespace vrpc::world::testing
