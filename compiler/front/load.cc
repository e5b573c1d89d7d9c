#include "compiler/front/load.h"

#include <filesystem>

#include "compiler/spec/parse.h"
#include "compiler/spec/resolve.h"
#include "compiler/world/map_loader.h"

namespace vrpc::front {

std::optional<LoadedMission> load_mission(const std::string& spec_path,
                                          const std::string& map_override, MapUse use,
                                          Diagnostics& diags) {
  LoadedMission lm;
  try {
    lm.spec = SourceFile::read(spec_path);
  } catch (const std::exception& e) {
    diags.error(nullptr, {}, e.what());
    return std::nullopt;
  }
  spec::MissionParse mp = spec::parse_mission(lm.spec);
  diags.append(mp.diags);
  if (!mp.mission) return std::nullopt;
  lm.mission = std::move(*mp.mission);
  if (use == MapUse::kNone) return lm;

  std::string map_path = map_override;
  if (map_path.empty()) {
    if (!lm.mission.map) {
      if (use == MapUse::kIfNamed) return lm;
      diags.error(lm.spec, Span{0, 0},
                  "the mission names no map; add a line 'map \"path.yaml\"' or pass --map");
      return std::nullopt;
    }
    map_path = (std::filesystem::path(spec_path).parent_path() / *lm.mission.map)
                   .lexically_normal()
                   .string();
  }
  try {
    lm.map_src = SourceFile::read(map_path);
  } catch (const std::exception& e) {
    if (map_override.empty())
      diags.error(lm.spec, lm.mission.map_span, std::string(e.what()) + " (the mission's map)");
    else
      diags.error(nullptr, {}, e.what());
    return std::nullopt;
  }
  world::MapParse loaded = world::load_map(lm.map_src);
  diags.append(loaded.diags);
  if (!loaded.map) return std::nullopt;
  lm.map_path = map_path;
  lm.world = std::make_unique<world::World>(std::move(*loaded.map));

  spec::NameTable names;
  names.regions = lm.world->names().regions;
  for (const world::ObjectClassInfo& c : lm.world->names().classes)
    names.classes.emplace_back(c.name, c.instances);
  Diagnostics rd = spec::resolve_names(lm.mission, names);
  diags.append(rd);
  if (rd.has_errors()) return std::nullopt;
  return lm;
}

}  // namespace vrpc::front
