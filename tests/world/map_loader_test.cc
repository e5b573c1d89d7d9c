// Loading the shipped maps, and golden diagnostics for bad maps.
#include "compiler/world/map_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "compiler/world/names.h"
#include "compiler/world/pgm.h"

namespace vrpc::world {
namespace {

namespace fs = std::filesystem;

std::string source_path(const std::string& rel) {
  return std::string(VRPC_SOURCE_DIR) + "/" + rel;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Loads a file of the tree under its tree-relative display name.
MapParse load_rel(const std::string& rel) {
  auto file = std::make_shared<SourceFile>(rel, slurp(source_path(rel)));
  MapLoadOptions opts;
  opts.base_dir = fs::path(source_path(rel)).parent_path().string();
  return load_map(file, opts);
}

class ShippedMap : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedMap, LoadsWithoutDiagnostics) {
  MapParse r = load_rel(std::string("maps/") + GetParam() + ".yaml");
  EXPECT_EQ(render_to_string(r.diags), "");
  ASSERT_TRUE(r.map.has_value());
  const Map& m = *r.map;
  EXPECT_EQ(m.name, GetParam());
  for (const char* name : {"A", "B", "C", "D"}) EXPECT_NE(m.find_region(name), nullptr) << name;
  EXPECT_DOUBLE_EQ(m.robot.footprint_radius, 0.35);
  for (const Region& reg : m.regions) EXPECT_GT(signed_area(reg.polygon), 0) << reg.name;
}

INSTANTIATE_TEST_SUITE_P(Maps, ShippedMap, ::testing::Values("hospital", "hospital_large", "lab"));

TEST(ShippedMap, HospitalContents) {
  MapParse r = load_map_file(source_path("maps/hospital.yaml"));
  ASSERT_TRUE(r.map);
  MapNames n = MapNames::of(*r.map);
  EXPECT_EQ(n.regions, (std::vector<std::string>{"A", "B", "C", "D"}));
  ASSERT_EQ(n.classes.size(), 3u);
  EXPECT_EQ(n.classes[0].name, "nurse");
  EXPECT_EQ(n.classes[2].name, "can");
  EXPECT_EQ(n.instance_count("doctor"), 1u);
  EXPECT_EQ(n.unknown_region_message("room_d"), "no region named 'room_d'; regions are A, B, C, D");
  EXPECT_EQ(n.unknown_class_message("docter"),
            "no object class named 'docter'; classes are nurse (1), doctor (1), can (1); did you "
            "mean 'doctor'?");
  const ObjectInstance* b = r.map->find_object("b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->object_class, "can");
  EXPECT_FALSE(b->movable);
  EXPECT_TRUE(r.map->find_object("nurse_1")->movable);
}

TEST(MapNames, ChecksMissionPropositions) {
  using ltl::Formula;
  MapParse r = load_map_file(source_path("maps/hospital.yaml"));
  ASSERT_TRUE(r.map);
  MapNames n = MapNames::of(*r.map);
  auto check = [&](Formula f) { return n.check_proposition(f.prop()); };
  EXPECT_EQ(check(Formula::ap("A")), "");
  EXPECT_EQ(check(Formula::ap("can")), "");
  EXPECT_EQ(check(Formula::object("doctor", Formula::Or(Formula::ap("B"), Formula::ap("C")))), "");
  EXPECT_EQ(check(Formula::ap("room_d")),
            "no region or object class named 'room_d'; regions are A, B, C, D; classes are nurse "
            "(1), doctor (1), can (1)");
  EXPECT_EQ(check(Formula::ap("nurce")),
            "no region or object class named 'nurce'; regions are A, B, C, D; classes are nurse "
            "(1), doctor (1), can (1); did you mean 'nurse'?");
  EXPECT_EQ(check(Formula::object("doctor", Formula::ap("room_b"))),
            "in binding 'room_b': no region named 'room_b'; regions are A, B, C, D");
  EXPECT_EQ(check(Formula::object("patient", Formula::ap("B"))),
            "no object class named 'patient'; classes are nurse (1), doctor (1), can (1)");
}

TEST(ShippedMap, HospitalLargeStairs) {
  MapParse r = load_map_file(source_path("maps/hospital_large.yaml"));
  ASSERT_TRUE(r.map);
  ASSERT_EQ(r.map->terrain.size(), 1u);
  const TerrainArea& t = r.map->terrain[0];
  EXPECT_EQ(t.kind, TerrainKind::kStairs);
  EXPECT_EQ(t.from_level, 0);
  EXPECT_EQ(t.to_level, 1);
  EXPECT_DOUBLE_EQ(t.rise, 1.5);
  EXPECT_EQ(r.map->find_region("E")->level, 1);
  EXPECT_EQ(MapNames::of(*r.map).instance_count("patient"), 2u);
}

TEST(ShippedMap, LabOccupancy) {
  MapParse r = load_map_file(source_path("maps/lab.yaml"));
  ASSERT_TRUE(r.map);
  ASSERT_TRUE(r.map->occupancy);
  const OccupancyGrid& g = *r.map->occupancy;
  EXPECT_EQ(g.width, 208);
  EXPECT_EQ(g.height, 168);
  EXPECT_TRUE(g.blocked_at({0.0, 4.0}));    // west wall
  EXPECT_TRUE(g.blocked_at({5.0, 1.0}));    // partition
  EXPECT_FALSE(g.blocked_at({1.0, 1.0}));   // start
  EXPECT_TRUE(g.blocked_at({-0.15, 4.0}));  // unknown outside the wall counts as occupied
  EXPECT_EQ(r.map->robot.start_name, "1");
}

// ---- PGM ----

TEST(Pgm, ReadsAsciiAndBinary) {
  GrayImage a = parse_pgm("P2\n# comment\n3 2\n255\n0 128 255\n10 20 30\n");
  EXPECT_EQ(a.width, 3);
  EXPECT_EQ(a.height, 2);
  EXPECT_EQ(a.at(1, 0), 128);
  EXPECT_EQ(a.at(2, 1), 30);
  std::string bin = "P5 2 2 255\n";
  bin += std::string{'\x00', '\x7f', '\xfe', '\xff'};
  GrayImage b = parse_pgm(bin);
  EXPECT_EQ(b.at(0, 1), 254);
  EXPECT_EQ(b.at(1, 1), 255);
}

TEST(Pgm, RejectsOtherFormats) {
  try {
    parse_pgm("P6\n1 1\n255\nabc");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "not a PGM image: magic 'P6'; vrpc reads P2 (ASCII) and P5 (binary) PGM");
  }
  EXPECT_THROW(parse_pgm("P5 4 4 255\nab"), std::runtime_error);
  EXPECT_THROW(parse_pgm("P2 1 1 100 200"), std::runtime_error);
}

// ---- golden bad maps: tests/world/data/bad_*.yaml against bad_*.expected ----
// Set VRPC_UPDATE_GOLDEN=1 to rewrite the expected files (then review them).

TEST(BadMaps, MatchGoldenDiagnostics) {
  fs::path dir = source_path("tests/world/data");
  std::vector<fs::path> cases;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml" && e.path().filename().string().rfind("bad_", 0) == 0)
      cases.push_back(e.path());
  std::sort(cases.begin(), cases.end());
  ASSERT_GE(cases.size(), 10u);
  bool update = std::getenv("VRPC_UPDATE_GOLDEN") != nullptr;
  for (const fs::path& p : cases) {
    std::string rel = "tests/world/data/" + p.filename().string();
    MapParse r = load_rel(rel);
    std::string got = render_to_string(r.diags);
    fs::path expected = p;
    expected.replace_extension(".expected");
    if (update) std::ofstream(expected) << got;
    EXPECT_EQ(got, slurp(expected.string())) << rel;
    EXPECT_FALSE(r.diags.empty()) << rel;
    // A map comes back exactly when there is no error.
    EXPECT_EQ(r.map.has_value(), !r.diags.has_errors()) << rel;
  }
}

TEST(MapLoader, NormalisesPolygonsAndAcceptsEmptySections) {
  std::string text =
      "format: vrpc-map\nversion: 1\nbounds: {min: [0, 0], max: [10, 10]}\n"
      "regions:\n  - name: A\n    polygon: [[0, 0], [0, 4], [4, 4], [4, 0], [0, 0]]\n"
      "objects:\nterrain: []\nstart: {x: 5, y: 5}\n";
  MapParse r = load_map(std::make_shared<SourceFile>("<t>", text));
  ASSERT_TRUE(r.map) << render_to_string(r.diags);
  EXPECT_TRUE(r.diags.empty()) << render_to_string(r.diags);
  const Polygon& a = r.map->regions[0].polygon;
  EXPECT_EQ(a.size(), 4u);       // the repeated closing vertex is dropped
  EXPECT_GT(signed_area(a), 0);  // clockwise input stored counterclockwise
  EXPECT_DOUBLE_EQ(signed_area(a), 16.0);
  EXPECT_TRUE(r.map->objects.empty());
  EXPECT_EQ(r.map->robot.footprint_radius, 0.35);  // the default
}

TEST(BadMaps, UnreadableFileIsAnErrorWithoutLocation) {
  MapParse r = load_map_file("/nonexistent/x.yaml");
  ASSERT_EQ(r.diags.list().size(), 1u);
  EXPECT_EQ(r.diags.list()[0].file, nullptr);
  EXPECT_FALSE(r.map);
}

TEST(BadMaps, MessageForTwoVertexRegion) {
  std::string text =
      "format: vrpc-map\nversion: 1\nbounds: {min: [0, 0], max: [10, 10]}\nregions:\n"
      "  - name: B\n    polygon: [[1, 1], [2, 2]]\nstart: {x: 5, y: 5}\n";
  MapParse r = load_map(std::make_shared<SourceFile>("maps/x.yaml", text));
  EXPECT_EQ(render_to_string(r.diags),
            "vrpc: maps/x.yaml:6:14: error: region 'B' polygon has 2 vertices; a polygon needs at "
            "least 3\n"
            "      polygon: [[1, 1], [2, 2]]\n"
            "               ^~~~~~~~~~~~~~~~\n");
}

}  // namespace
}  // namespace vrpc::world

namespace vrpc::world {
namespace {

// Random edits of the shipped maps never crash the loader, and a map comes
// back exactly when there is no error.
TEST(BadMaps, RandomEditsNeverCrash) {
  std::mt19937_64 rng(31337);
  const std::string alphabet = "[]{}:,-# \n\"'0123456789.abAx";
  int loaded = 0, rejected = 0;
  for (const char* name : {"hospital", "hospital_large", "lab"}) {
    std::string text = slurp(source_path(std::string("maps/") + name + ".yaml"));
    for (int round = 0; round < 150; ++round) {
      std::string t = text;
      int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits; ++e) {
        std::size_t at = rng() % t.size();
        switch (rng() % 3) {
          case 0:
            t.erase(at, 1 + rng() % 3);
            break;
          case 1:
            t.insert(at, 1, alphabet[rng() % alphabet.size()]);
            break;
          default:
            t[at] = alphabet[rng() % alphabet.size()];
            break;
        }
      }
      MapLoadOptions opts;
      opts.base_dir = source_path("maps");
      opts.connectivity_checks = false;  // keeps 450 loads fast
      MapParse r = load_map(std::make_shared<SourceFile>(name, t), opts);
      ASSERT_EQ(r.map.has_value(), !r.diags.has_errors());
      (void)render_to_string(r.diags);  // every span renders
      (r.map ? loaded : rejected)++;
    }
  }
  EXPECT_GT(rejected, 50);
  EXPECT_GT(loaded, 50);
}

}  // namespace
}  // namespace vrpc::world
