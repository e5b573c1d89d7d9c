#include "tests/support/world_generator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "compiler/world/map_loader.h"
#include "compiler/world/world.h"
#include "runtime/backends/scenario.h"
#include "tests/support/gen_random.h"
#include "tests/support/placement.h"
#include "tests/support/reach_grid.h"
#include "tests/support/yaml_text.h"

namespace vrpc::gen {

using Fate = WorldSummary::Fate;

const char* fate_name(Fate f) {
  switch (f) {
    case Fate::kKept:
      return "kept";
    case Fate::kMovedRoom:
      return "moved-room";
    case Fate::kMovedWithin:
      return "moved-within";
    case Fate::kAbsent:
      return "absent";
  }
  return "?";
}

int WorldSummary::count(Fate f) const {
  return static_cast<int>(
      std::count_if(priors.begin(), priors.end(), [&](const Prior& p) { return p.fate == f; }));
}

namespace {

/// Whether a furniture piece of the room blocks the sight line a→b.
bool blocked(const MapSummary& m, int room, world::Point a, world::Point b) {
  for (const MapSummary::Furniture& f : m.furniture) {
    if (f.room != room) continue;
    if (world::contains(f.polygon, a) || world::contains(f.polygon, b) ||
        !world::segment_polygon_crossings(a, b, f.polygon).empty())
      return true;
  }
  return false;
}

std::vector<int> doors_of(const MapSummary& m, int room) {
  std::vector<int> out;
  for (std::size_t d = 0; d < m.doors.size(); ++d)
    if (m.doors[d].room_a == room || m.doors[d].room_b == room) out.push_back(static_cast<int>(d));
  return out;
}

/// Every sight line from a point just inside each door of the room to p
/// crosses the room's furniture (in the plan: a tall object may still show
/// over a low piece).
bool hidden_from_doors(const MapSummary& m, const Placer& pl, int room, world::Point p) {
  std::vector<int> ds = doors_of(m, room);
  if (ds.empty()) return false;
  return std::all_of(ds.begin(), ds.end(),
                     [&](int d) { return blocked(m, room, pl.door_point(d, room, 0.3), p); });
}

world::Point centroid(const world::Polygon& poly) {
  world::Point c;
  for (world::Point p : poly) c = c + p;
  return (1.0 / static_cast<double>(poly.size())) * c;
}

/// A place behind a furniture piece as seen from a door of its room.
std::optional<std::pair<world::Point, int>> hidden_spot(const MapSummary& m, const Placer& pl,
                                                        double shape_r, double radius,
                                                        const std::vector<Disc>& discs, Rng& rng) {
  if (m.furniture.empty()) return std::nullopt;
  const double pass = passage_width(m.footprint_radius);
  for (int t = 0; t < 120; ++t) {
    const MapSummary::Furniture& f = m.furniture[rng.index(m.furniture.size())];
    std::vector<int> ds = doors_of(m, f.room);
    if (ds.empty()) continue;
    world::Point door = pl.door_point(ds[rng.index(ds.size())], f.room, 0.3);
    world::Point c = centroid(f.polygon);
    double reach = 0;
    for (world::Point v : f.polygon) reach = std::max(reach, world::distance(v, c));
    world::Point dir = c - door;
    double len = world::norm(dir);
    if (len < 1e-6) continue;
    dir = (1.0 / len) * dir;
    world::Point side{-dir.y, dir.x};
    double along = reach + shape_r + pass + rng.uniform(0, 1.2);
    double lateral = rng.uniform(-0.5, 0.5) * reach;
    world::Point p = round_cm(c + along * dir + lateral * side);
    if (pl.fits(f.room, p, shape_r, radius, discs) && hidden_from_doors(m, pl, f.room, p))
      return std::pair{p, f.room};
  }
  return std::nullopt;
}

}  // namespace

GeneratedWorld generate_world(const GeneratedMap& gm, std::uint64_t seed, const WorldOptions& o) {
  const MapSummary& m = gm.summary;
  world::MapLoadOptions lo;
  lo.connectivity_checks = false;
  world::MapParse mp =
      world::load_map(std::make_shared<SourceFile>("<generated map>", gm.yaml), lo);
  if (!mp.map)
    throw std::logic_error("generate_world: the map does not load:\n" + render_to_string(mp.diags));
  const world::World w(std::move(*mp.map));
  const ReachGrid grid(w);
  const Placer placer(m, grid);
  Rng rng(seed);
  WorldSummary ws;
  ws.seed = seed;
  const int nrooms = static_cast<int>(m.rooms.size());

  // 1. What happened to each prior.
  for (const MapSummary::Instance& i : m.instances) {
    WorldSummary::Prior p{i.id,       i.object_class, Fate::kKept, i.position,
                          i.position, i.room,         i.room};
    double u = rng.unit();
    if (u < o.absent_probability)
      p.fate = Fate::kAbsent;
    else if ((u -= o.absent_probability) < o.moved_room_probability && nrooms > 1)
      p.fate = Fate::kMovedRoom;
    else if ((u -= o.moved_room_probability) < o.moved_within_probability)
      p.fate = Fate::kMovedWithin;
    ws.priors.push_back(p);
  }
  for (;;) {
    int wrong = static_cast<int>(ws.priors.size()) - ws.count(Fate::kKept);
    if (wrong >= o.min_wrong_priors || wrong == static_cast<int>(ws.priors.size())) break;
    std::vector<int> kept;
    for (std::size_t k = 0; k < ws.priors.size(); ++k)
      if (ws.priors[k].fate == Fate::kKept) kept.push_back(static_cast<int>(k));
    ws.priors[kept[rng.index(kept.size())]].fate = nrooms > 1 ? Fate::kMovedRoom : Fate::kAbsent;
  }

  // 2. Where the moved ones are (among the kept ones); one that finds no
  // place is absent instead.
  std::vector<Disc> discs;
  for (const WorldSummary::Prior& p : ws.priors)
    if (p.fate == Fate::kKept)
      discs.push_back({p.map_position, backends::default_shape(p.object_class).bounding_radius()});
  for (std::size_t k = 0; k < ws.priors.size(); ++k) {
    WorldSummary::Prior& p = ws.priors[k];
    if (p.fate != Fate::kMovedRoom && p.fate != Fate::kMovedWithin) continue;
    const MapSummary::Instance& mi = m.instances[k];
    double shape_r = backends::default_shape(p.object_class).bounding_radius();
    std::optional<world::Point> at;
    if (p.fate == Fate::kMovedRoom) {
      int first = static_cast<int>(rng.index(nrooms));
      for (int j = 0; j < nrooms && !at; ++j) {
        int r = (first + j) % nrooms;
        if (r == p.map_room) continue;
        at = placer.sample(r, shape_r, mi.radius, discs, rng);
        if (at) p.true_room = r;
      }
    } else {
      for (int t = 0; t < 10 && !at; ++t) {
        at = placer.sample(p.map_room, shape_r, mi.radius, discs, rng);
        if (at && world::distance(*at, p.map_position) <= mi.radius + 0.5) at.reset();
      }
    }
    if (!at) {
      p.fate = Fate::kAbsent;
      continue;
    }
    p.true_position = *at;
    discs.push_back({*at, shape_r});
  }

  // 3. Instances the map does not know.
  std::vector<std::pair<std::string, int>> wanted;  // class, how many
  std::vector<std::string> classes;
  for (const MapSummary::Instance& i : m.instances)
    if (std::find(classes.begin(), classes.end(), i.object_class) == classes.end())
      classes.push_back(i.object_class);
  for (const std::string& c : classes) {
    int n = rng.chance(o.extra_probability) ? rng.integer(1, o.max_extras_per_class) : 0;
    bool present = std::any_of(ws.priors.begin(), ws.priors.end(), [&](const auto& p) {
      return p.object_class == c && p.fate != Fate::kAbsent;
    });
    if (n == 0 && !present && o.keep_every_class) n = 1;
    wanted.push_back({c, n});
  }
  for (const std::string& c : m.declared_classes) {
    int n = rng.chance(o.declared_present_probability) ? rng.integer(1, o.max_extras_per_class) : 0;
    if (n == 0 && o.keep_every_class) n = 1;
    wanted.push_back({c, n});
  }
  for (const auto& [c, n] : wanted) {
    double shape_r = backends::default_shape(c).bounding_radius();
    // The interaction radius of the class in the map, or a person's/object's default.
    double radius = backends::is_person_class(c) ? 1.0 : 0.6;
    for (const MapSummary::Instance& i : m.instances)
      if (i.object_class == c) radius = i.radius;
    int made = 0;
    for (int k = 0; k < n; ++k) {
      std::optional<std::pair<world::Point, int>> spot;
      if (rng.chance(o.hidden_probability))
        spot = hidden_spot(m, placer, shape_r, radius, discs, rng);
      int first = static_cast<int>(rng.index(nrooms));
      for (int j = 0; j < nrooms && !spot; ++j) {
        int r = (first + j) % nrooms;
        if (auto p = placer.sample(r, shape_r, radius, discs, rng)) spot = std::pair{*p, r};
      }
      if (!spot) continue;
      discs.push_back({spot->first, shape_r});
      ws.extras.push_back({c + "_x" + std::to_string(++made), c, spot->first, spot->second,
                           hidden_from_doors(m, placer, spot->second, spot->first), false});
    }
  }

  // 4. People walking from a room through a door into the next room and back.
  struct Walk {
    world::Point wa, wb, end;
    double speed, start;
  };
  std::vector<Walk> walks;
  int walkers = rng.integer(0, o.max_walkers);
  const double person_r = backends::default_shape("person").bounding_radius();
  auto walkable = [&](world::Point a, world::Point b) {
    return !w.collision().capsule_collides(a, b, person_r + 0.05);
  };
  for (int k = 0; k < walkers && !m.doors.empty(); ++k) {
    for (int t = 0; t < 30; ++t) {
      int d = static_cast<int>(rng.index(m.doors.size()));
      int a = m.doors[d].room_a, b = m.doors[d].room_b;
      if (rng.chance(0.5)) std::swap(a, b);
      std::optional<world::Point> p0 = placer.sample(a, person_r, 1.0, discs, rng, 40);
      std::optional<world::Point> p1 = placer.sample(b, person_r, 1.0, discs, rng, 40);
      if (!p0 || !p1) continue;
      world::Point wa = round_cm(placer.door_point(d, a, 0.7));
      world::Point wb = round_cm(placer.door_point(d, b, 0.7));
      if (!walkable(*p0, wa) || !walkable(wa, wb) || !walkable(wb, *p1)) continue;
      walks.push_back({wa, wb, *p1, std::round(rng.uniform(0.5, 1.1) * 100) / 100,
                       std::round(rng.uniform(0, 20) * 10) / 10});
      ws.extras.push_back({"passerby_" + std::to_string(k + 1), "person", *p0, a,
                           hidden_from_doors(m, placer, a, *p0), true});
      break;
    }
  }

  // 5. The file.
  std::string y;
  int hidden = static_cast<int>(std::count_if(ws.extras.begin(), ws.extras.end(),
                                              [](const auto& e) { return e.hidden && !e.walker; }));
  y += "# Generated by tests/support/world_generator.h from seed " + std::to_string(seed) +
       " over map gen_" + std::to_string(m.seed) + ": " +
       std::to_string(ws.count(Fate::kMovedRoom)) + " priors in another room, " +
       std::to_string(ws.count(Fate::kMovedWithin)) + " elsewhere in their room, " +
       std::to_string(ws.count(Fate::kAbsent)) + " absent; " +
       std::to_string(ws.extras.size() - walks.size()) + " unknown instances (" +
       std::to_string(hidden) + " hidden behind furniture), " + std::to_string(walks.size()) +
       " walking.\n";
  y += "# Only how the map is wrong; vrpc sim's variations add per-run noise on top\n";
  y += "# (docs/GENERATED_WORLDS.md).\n";
  y += "format: vrpc-scenario\nversion: 1\n";
  y += "name: gen_" + std::to_string(m.seed) + "_world_" + std::to_string(seed) + "\n";
  y += "map: " + o.map_path + "\n";
  y += "seed: " + std::to_string(seed) + "\n";
  y += "time_limit: " + fmt(o.time_limit) + "\n";
  if (!ws.priors.empty()) y += "instances:\n";
  for (const WorldSummary::Prior& p : ws.priors) {
    y += "  - {id: " + p.id;
    if (p.fate == Fate::kAbsent) y += ", absent: true";
    if (p.fate == Fate::kMovedRoom || p.fate == Fate::kMovedWithin)
      y += ", position: " + fmt_point(p.true_position);
    y += "}   # " + std::string(fate_name(p.fate)) + ", map: " + m.rooms[p.map_room].name;
    if (p.fate == Fate::kMovedRoom || p.fate == Fate::kMovedWithin)
      y += ", world: " + m.rooms[p.true_room].name;
    y += "\n";
  }
  if (!ws.extras.empty()) y += "objects:\n";
  std::size_t walk = 0;
  for (const WorldSummary::Extra& e : ws.extras) {
    std::string where = "   # in " + m.rooms[e.room].name;
    if (e.hidden) where += ", hidden from its doors behind furniture";
    if (!e.walker) {
      y += "  - {id: " + e.id + ", class: " + e.object_class +
           ", position: " + fmt_point(e.position) + "}" + where + "\n";
      continue;
    }
    const Walk& wk = walks[walk++];
    y += "  - id: " + e.id + where + ", walks through a door and back\n";
    y += "    class: " + e.object_class + "\n";
    y += "    position: " + fmt_point(e.position) + "\n";
    y += "    route:\n";
    y += "      waypoints: [" + fmt_point(wk.wa) + ", " + fmt_point(wk.wb) +
         ", {at: " + fmt_point(wk.end) + ", pause: 3}, " + fmt_point(wk.wb) + ", " +
         fmt_point(wk.wa) + "]\n";
    y += "      speed: " + fmt(wk.speed) + "\n";
    y += "      mode: loop\n";
    y += "      start: " + fmt(wk.start) + "\n";
  }
  return {std::move(y), std::move(ws)};
}

}  // namespace vrpc::gen
