#include "tests/support/generated_files.h"

#include <filesystem>
#include <stdexcept>

#include "compiler/common/atomic_write.h"

namespace vrpc::gen {

GeneratedFiles write_generated(const std::string& dir, const GeneratedMap& map,
                               const GeneratedWorld* world) {
  namespace fs = std::filesystem;
  if (world && world->yaml.find("\nmap: map.yaml\n") == std::string::npos)
    throw std::invalid_argument("write_generated: the world's map: must be map.yaml");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("write_generated: cannot create " + dir + ": " + ec.message());
  GeneratedFiles out{dir, (fs::path(dir) / "map.yaml").string(), ""};
  write_file_atomically(out.map, map.yaml);
  if (world) {
    out.world = (fs::path(dir) / "world.yaml").string();
    write_file_atomically(out.world, world->yaml);
  }
  return out;
}

GeneratedFiles write_generated(const std::string& dir, std::uint64_t map_seed,
                               std::uint64_t world_seed, const MapOptions& map_options,
                               const WorldOptions& world_options) {
  GeneratedMap m = generate_map(map_seed, map_options);
  GeneratedWorld w = generate_world(m, world_seed, world_options);
  return write_generated(dir, m, &w);
}

}  // namespace vrpc::gen
