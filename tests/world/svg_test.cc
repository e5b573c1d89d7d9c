// The SVG picture of a map.
#include "compiler/world/svg.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "tests/world/world_test_util.h"

namespace vrpc::world {
namespace {

TEST(Svg, DrawsEveryPartOfTheMap) {
  for (const char* name : {"hospital", "hospital_large", "lab"}) {
    Map m = testing::shipped_map(name);
    SvgOptions o;
    o.paths.push_back({{m.robot.start.position(), {3, 3}}, "blue", 0.05});
    std::string svg = map_to_svg(m, o);
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_NE(svg.find(">A</text>"), std::string::npos) << name;
    EXPECT_NE(svg.find("<polyline"), std::string::npos);
    // One pair of circles per object.
    std::size_t circles = 0;
    for (std::size_t p = 0; (p = svg.find("<circle", p)) != std::string::npos; ++p) ++circles;
    EXPECT_EQ(circles, 2 * m.objects.size() + 1) << name;
    // VRPC_SVG_DIR=dir writes the pictures for a look.
    if (const char* dir = std::getenv("VRPC_SVG_DIR"))
      std::ofstream(std::string(dir) + "/" + name + ".svg") << svg;
  }
}

}  // namespace
}  // namespace vrpc::world
