// gen_world: writes a generated map and world into a directory, with an SVG
// picture of both, for looking at the generator's output by eye.
//
//   build/bin/gen_world MAP_SEED [WORLD_SEED] DIR
//
// writes DIR/map.yaml, DIR/world.yaml (`map: map.yaml`) and DIR/world.svg:
// the map (compiler/world/svg.h) with red lines from each moved prior's map
// position to its true one, a red cross on each absent prior, a blue ring on
// each unknown instance (purple when hidden behind furniture) and a green
// ring where each walker starts. WORLD_SEED defaults to MAP_SEED.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "compiler/common/atomic_write.h"
#include "compiler/world/map_loader.h"
#include "compiler/world/svg.h"
#include "tests/support/generated_files.h"

namespace {

vrpc::world::SvgPath ring(vrpc::world::Point c, double r, const std::string& colour) {
  vrpc::world::SvgPath p{{}, colour, 0.06};
  for (int k = 0; k <= 24; ++k)
    p.points.push_back(
        {c.x + r * std::cos(2 * M_PI * k / 24), c.y + r * std::sin(2 * M_PI * k / 24)});
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vrpc;
  if (argc != 3 && argc != 4) {
    std::cerr << "usage: gen_world MAP_SEED [WORLD_SEED] DIR\n";
    return 2;
  }
  std::uint64_t map_seed = std::strtoull(argv[1], nullptr, 10);
  std::uint64_t world_seed = argc == 4 ? std::strtoull(argv[2], nullptr, 10) : map_seed;
  std::string dir = argv[argc - 1];
  try {
    gen::GeneratedMap m = gen::generate_map(map_seed);
    gen::GeneratedWorld w = gen::generate_world(m, world_seed);
    gen::GeneratedFiles files = gen::write_generated(dir, m, &w);
    world::MapParse mp = world::load_map_file(files.map);
    if (!mp.map) {
      std::cerr << render_to_string(mp.diags);
      return 2;
    }
    if (!mp.diags.empty()) std::cerr << render_to_string(mp.diags);
    world::SvgOptions so;
    for (const gen::WorldSummary::Prior& p : w.summary.priors) {
      if (p.fate == gen::WorldSummary::Fate::kAbsent) {
        world::Point c = p.map_position;
        so.paths.push_back({{{c.x - 0.3, c.y - 0.3}, {c.x + 0.3, c.y + 0.3}}, "#d62728", 0.08});
        so.paths.push_back({{{c.x - 0.3, c.y + 0.3}, {c.x + 0.3, c.y - 0.3}}, "#d62728", 0.08});
      } else if (p.fate != gen::WorldSummary::Fate::kKept) {
        so.paths.push_back({{p.map_position, p.true_position}, "#d62728", 0.06});
        so.paths.push_back(ring(p.true_position, 0.3, "#d62728"));
      }
    }
    for (const gen::WorldSummary::Extra& e : w.summary.extras)
      so.paths.push_back(ring(e.position, 0.35,
                              e.walker   ? "#2ca02c"
                              : e.hidden ? "#9467bd"
                                         : "#1f77b4"));
    std::string svg = world::map_to_svg(*mp.map, so);
    write_file_atomically(dir + "/world.svg", svg);
    std::cout << files.map << "\n" << files.world << "\n" << dir << "/world.svg\n";
  } catch (const std::exception& e) {
    std::cerr << "gen_world: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
