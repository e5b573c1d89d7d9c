#include "tests/support/map_generator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "compiler/world/map_loader.h"
#include "compiler/world/world.h"
#include "runtime/backends/scenario.h"
#include "tests/support/gen_random.h"
#include "tests/support/placement.h"
#include "tests/support/reach_grid.h"
#include "tests/support/yaml_text.h"

namespace vrpc::gen {

std::vector<ClassSpec> default_classes() {
  return {
      {"nurse", 0, 2, 1.0, true}, {"doctor", 0, 2, 1.0, true},  {"patient", 0, 2, 1.0, false},
      {"can", 1, 3, 0.8, false},  {"bottle", 0, 2, 0.6, false}, {"bag", 0, 2, 0.6, false},
  };
}

const char* topology_name(Topology t) {
  switch (t) {
    case Topology::kAny:
      return "any";
    case Topology::kSplit:
      return "split";
    case Topology::kCorridor:
      return "corridor";
  }
  return "?";
}

int MapSummary::room_at(world::Point p) const {
  for (std::size_t i = 0; i < rooms.size(); ++i)
    if (rooms[i].box.contains(p)) return static_cast<int>(i);
  return -1;
}

namespace {

// The layout is drawn in whole millimetres, so that walls of neighbouring
// rooms meet exactly and the text is exact.
struct IBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
  long long area() const { return static_cast<long long>(w()) * h(); }
};

struct IPoint {
  int x = 0, y = 0;
};

struct IRoom {
  IBox box;
  bool corridor = false;
};

/// The wall two rooms share: on the line x = line (vertical) or y = line,
/// over [o0, o1] along it.
struct Shared {
  bool vertical = false;
  int line = 0;
  int o0 = 0, o1 = 0;
};

struct IDoor {
  int a = 0, b = 0;
  Shared wall;
  int lo = 0, hi = 0;  // the opening between the wall ends, along the wall
  bool narrow = false;
};

struct IPiece {
  std::string kind;
  int room = 0;
  std::vector<IPoint> poly;
  IBox bbox;
};

struct Layout {
  IBox building;
  std::vector<IRoom> rooms;
  std::vector<std::pair<int, int>> tree;  // room pairs whose doors join every room
};

int mm(double metres) {
  return static_cast<int>(std::llround(metres * 1000));
}

/// v rounded down to a multiple of step (v >= 0).
int floor_to(double v, int step) {
  return static_cast<int>(std::floor(v / step)) * step;
}

world::Point metres(IPoint p) {
  return {p.x / 1000.0, p.y / 1000.0};
}

world::Box2 metres(const IBox& b) {
  return {{b.x0 / 1000.0, b.y0 / 1000.0}, {b.x1 / 1000.0, b.y1 / 1000.0}};
}

world::Polygon box_polygon(const IBox& b) {
  return {metres(IPoint{b.x0, b.y0}), metres(IPoint{b.x1, b.y0}), metres(IPoint{b.x1, b.y1}),
          metres(IPoint{b.x0, b.y1})};
}

std::optional<Shared> shared_wall(const IBox& a, const IBox& b) {
  if (a.x1 == b.x0 || b.x1 == a.x0) {
    Shared s{true, a.x1 == b.x0 ? a.x1 : a.x0, std::max(a.y0, b.y0), std::min(a.y1, b.y1)};
    if (s.o1 > s.o0) return s;
  }
  if (a.y1 == b.y0 || b.y1 == a.y0) {
    Shared s{false, a.y1 == b.y0 ? a.y1 : a.y0, std::max(a.x0, b.x0), std::min(a.x1, b.x1)};
    if (s.o1 > s.o0) return s;
  }
  return std::nullopt;
}

/// Millimetre constants drawn from the options.
struct Units {
  int t, fr, min_room, pass, margin = 300;
  int narrow_min, comfy_min, comfy_max;
  explicit Units(const MapOptions& o)
      : t(mm(o.wall_thickness)),
        fr(mm(o.footprint_radius)),
        min_room(floor_to(o.min_room_side * 1000, 50)),
        pass(mm(passage_width(o.footprint_radius))),
        narrow_min(mm(o.narrow_door_width)),
        comfy_min(mm(o.min_door_width)),
        comfy_max(mm(o.max_door_width)) {}
  /// The smallest wall piece a door fits in.
  int door_span() const { return narrow_min + t + 2 * margin; }
};

/// The rooms of the recursive splitting, and one joining pair per split.
std::optional<Layout> split_layout(Rng& rng, const IBox& building, int target, const Units& u) {
  struct Node {
    IBox box;
    int a = -1, b = -1;
  };
  std::vector<Node> nodes{{building}};
  std::vector<int> leaves{0};
  while (static_cast<int>(leaves.size()) < target) {
    std::vector<int> cand;
    long long total = 0;
    for (int l : leaves)
      if (nodes[l].box.w() >= 2 * u.min_room || nodes[l].box.h() >= 2 * u.min_room) {
        cand.push_back(l);
        total += nodes[l].box.area();
      }
    if (cand.empty()) break;
    double pick = rng.unit() * static_cast<double>(total);
    int chosen = cand.back();
    for (int l : cand) {
      pick -= static_cast<double>(nodes[l].box.area());
      if (pick < 0) {
        chosen = l;
        break;
      }
    }
    IBox b = nodes[chosen].box;
    bool can_v = b.w() >= 2 * u.min_room, can_h = b.h() >= 2 * u.min_room;
    bool vertical = can_v && (!can_h || rng.chance(b.w() >= b.h() ? 0.8 : 0.2));
    int len = vertical ? b.w() : b.h();
    int at = std::clamp(floor_to(rng.uniform(u.min_room, len - u.min_room), 50), u.min_room,
                        len - u.min_room);
    IBox lo = b, hi = b;
    if (vertical)
      lo.x1 = hi.x0 = b.x0 + at;
    else
      lo.y1 = hi.y0 = b.y0 + at;
    nodes[chosen].a = static_cast<int>(nodes.size());
    nodes.push_back({lo});
    nodes[chosen].b = static_cast<int>(nodes.size());
    nodes.push_back({hi});
    leaves.erase(std::find(leaves.begin(), leaves.end(), chosen));
    leaves.push_back(nodes[chosen].a);
    leaves.push_back(nodes[chosen].b);
  }
  Layout lay{building, {}, {}};
  std::map<int, int> room_of;  // node -> room index
  for (int l : leaves) {
    room_of[l] = static_cast<int>(lay.rooms.size());
    lay.rooms.push_back({nodes[l].box, false});
  }
  auto under = [&](int n) {
    std::vector<int> out, stack{n};
    while (!stack.empty()) {
      int k = stack.back();
      stack.pop_back();
      if (nodes[k].a < 0)
        out.push_back(room_of[k]);
      else
        stack.insert(stack.end(), {nodes[k].b, nodes[k].a});
    }
    return out;
  };
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].a < 0) continue;
    std::vector<std::pair<int, int>> cand;
    for (int ra : under(nodes[n].a))
      for (int rb : under(nodes[n].b)) {
        auto s = shared_wall(lay.rooms[ra].box, lay.rooms[rb].box);
        if (s && s->o1 - s->o0 >= u.door_span()) cand.push_back({ra, rb});
      }
    if (cand.empty()) return std::nullopt;
    lay.tree.push_back(cand[rng.index(cand.size())]);
  }
  return lay;
}

/// Splits [0, len] into k pieces of at least `min_piece`, cut points on 50 mm.
std::vector<int> partition(Rng& rng, int len, int k, int min_piece) {
  double extra = len - static_cast<double>(k) * min_piece;
  std::vector<double> s;
  for (int i = 1; i < k; ++i) s.push_back(rng.unit());
  std::sort(s.begin(), s.end());
  std::vector<int> cuts{0};
  for (int i = 1; i < k; ++i) cuts.push_back(i * min_piece + floor_to(extra * s[i - 1], 50));
  cuts.push_back(len);
  return cuts;
}

/// A corridor across the building with rooms off one or both sides; some
/// rooms are split in depth into an outer and an inner room.
std::optional<Layout> corridor_layout(Rng& rng, const IBox& building, int target, const Units& u,
                                      const MapOptions& o) {
  bool along_x = rng.chance(building.w() >= building.h() ? 0.8 : 0.2);
  int len = along_x ? building.w() : building.h();
  int depth = along_x ? building.h() : building.w();
  int cw = std::max(
      u.pass + 200,
      floor_to(rng.uniform(o.min_corridor_width * 1000, o.max_corridor_width * 1000), 100));
  bool both = depth >= cw + 2 * u.min_room && rng.chance(0.6);
  if (!both && depth < cw + u.min_room) return std::nullopt;
  int c0 = 0;
  if (both)
    c0 = std::clamp(floor_to(rng.uniform(u.min_room, depth - cw - u.min_room), 100), u.min_room,
                    depth - cw - u.min_room);
  else if (rng.chance(0.5))
    c0 = depth - cw;
  struct Band {
    int y0, y1;
    bool corridor_below;  // the corridor is at y0 (rooms open southwards)
  };
  std::vector<Band> bands;
  if (c0 > 0) bands.push_back({0, c0, false});
  if (c0 + cw < depth) bands.push_back({c0 + cw, depth, true});
  int kmax = len / u.min_room;
  int slots = std::max(target - 1, static_cast<int>(bands.size()));
  std::vector<int> per_band;
  if (bands.size() == 2) {
    int k0 = std::clamp(slots / 2 + rng.integer(-1, 1), 1, kmax);
    per_band = {k0, std::clamp(slots - k0, 1, kmax)};
  } else {
    per_band = {std::clamp(slots, 1, kmax)};
  }
  Layout lay{building, {}, {}};
  lay.rooms.push_back({{0, c0, len, c0 + cw}, true});
  std::vector<int> outer;  // rooms opening on the corridor
  for (std::size_t bi = 0; bi < bands.size(); ++bi) {
    std::vector<int> cuts = partition(rng, len, per_band[bi], u.min_room);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      outer.push_back(static_cast<int>(lay.rooms.size()));
      lay.rooms.push_back({{cuts[k], bands[bi].y0, cuts[k + 1], bands[bi].y1}, false});
      lay.tree.push_back({0, outer.back()});
    }
  }
  // Depth splits while rooms are wanted: an inner room behind an outer one.
  int total = static_cast<int>(lay.rooms.size());
  std::vector<int> deep;
  for (int r : outer)
    if (lay.rooms[r].box.h() >= 2 * u.min_room) deep.push_back(r);
  while (total < target && !deep.empty()) {
    std::size_t k = rng.index(deep.size());
    int r = deep[k];
    deep.erase(deep.begin() + static_cast<long>(k));
    IBox b = lay.rooms[r].box;
    bool corridor_below = b.y0 == c0 + cw;
    int at = std::clamp(floor_to(rng.uniform(u.min_room, b.h() - u.min_room), 50), u.min_room,
                        b.h() - u.min_room);
    IBox near = b, far = b;
    if (corridor_below)
      near.y1 = far.y0 = b.y0 + at;
    else
      near.y0 = far.y1 = b.y1 - at;
    lay.rooms[r].box = near;
    lay.tree.push_back({r, static_cast<int>(lay.rooms.size())});
    lay.rooms.push_back({far, false});
    ++total;
  }
  if (!along_x)
    for (IRoom& r : lay.rooms) r.box = {r.box.y0, r.box.x0, r.box.y1, r.box.x1};
  return lay;
}

/// A door in the shared wall of rooms a and b, or nothing when it has no room.
std::optional<IDoor> make_door(Rng& rng, int a, int b, const Shared& s, const Units& u,
                               const MapOptions& o) {
  bool narrow = rng.chance(o.narrow_door_probability);
  int clear = narrow ? mm(rng.uniform(o.narrow_door_width, o.min_door_width))
                     : mm(rng.uniform(o.min_door_width, o.max_door_width));
  clear = clear / 10 * 10;
  if (narrow) clear = std::min(clear, u.comfy_min - 10);
  int room = (s.o1 - s.o0) - 2 * u.margin;
  if (clear + u.t > room) {
    if (u.narrow_min + u.t > room) return std::nullopt;
    clear = (room - u.t) / 10 * 10;
  }
  clear = std::max(clear, u.narrow_min);
  int opening = clear + u.t;
  int lo = s.o0 + u.margin + floor_to(rng.uniform(0, room - opening), 10);
  IDoor d{a, b, s, lo, lo + opening, clear < u.comfy_min};
  return d;
}

/// A wall centre line piece: on x = line (vertical) or y = line, over [a, b].
struct WallSeg {
  bool vertical = false;
  int line = 0, a = 0, b = 0;
};

/// The room boxes' edges merged per line, less the door openings.
std::vector<WallSeg> wall_segments(const Layout& lay, const std::vector<IDoor>& doors) {
  std::map<std::pair<bool, int>, std::vector<std::pair<int, int>>> lines;  // (vertical, line)
  for (const IRoom& r : lay.rooms) {
    const IBox& b = r.box;
    lines[{false, b.y0}].push_back({b.x0, b.x1});
    lines[{false, b.y1}].push_back({b.x0, b.x1});
    lines[{true, b.x0}].push_back({b.y0, b.y1});
    lines[{true, b.x1}].push_back({b.y0, b.y1});
  }
  std::vector<WallSeg> out;
  for (auto& [key, iv] : lines) {
    std::sort(iv.begin(), iv.end());
    std::vector<std::pair<int, int>> merged;
    for (auto [a, b] : iv) {
      if (!merged.empty() && a <= merged.back().second)
        merged.back().second = std::max(merged.back().second, b);
      else
        merged.push_back({a, b});
    }
    std::vector<std::pair<int, int>> gaps;
    for (const IDoor& d : doors)
      if (d.wall.vertical == key.first && d.wall.line == key.second) gaps.push_back({d.lo, d.hi});
    std::sort(gaps.begin(), gaps.end());
    for (auto [a, b] : merged) {
      int at = a;
      for (auto [g0, g1] : gaps) {
        if (g1 <= a || g0 >= b) continue;
        if (g0 > at) out.push_back({key.first, key.second, at, g0});
        at = g1;
      }
      if (b > at) out.push_back({key.first, key.second, at, b});
    }
  }
  return out;
}

IBox bbox_of(const std::vector<IPoint>& poly) {
  IBox b{poly[0].x, poly[0].y, poly[0].x, poly[0].y};
  for (IPoint p : poly) {
    b.x0 = std::min(b.x0, p.x);
    b.y0 = std::min(b.y0, p.y);
    b.x1 = std::max(b.x1, p.x);
    b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

/// The gap between two boxes along the axis where it is largest (negative
/// when they overlap): their Euclidean distance is at least this.
int separation(const IBox& a, const IBox& b) {
  return std::max({b.x0 - a.x1, a.x0 - b.x1, b.y0 - a.y1, a.y0 - b.y1});
}

IBox to_mm(const world::Box2& b) {
  return {mm(b.min.x), mm(b.min.y), mm(b.max.x), mm(b.max.y)};
}

/// The furniture rules that keep every room's free floor connected and its
/// doors open: a piece stands against a wall (20 mm off its face) or a
/// passage width away from it, a passage width from every other piece, and
/// outside the keep-out boxes of the room's doors. (Pieces touching the
/// boundary at one place each and islands apart from everything cannot cut
/// the floor in two; the reachability grid checks the result anyway.)
bool piece_ok(const IBox& b, bool free_standing, const IBox& usable,
              const std::vector<IBox>& placed, const std::vector<IBox>& keepouts, int pass) {
  if (b.x0 < usable.x0 || b.y0 < usable.y0 || b.x1 > usable.x1 || b.y1 > usable.y1) return false;
  const int d[4] = {b.y0 - usable.y0, usable.x1 - b.x1, usable.y1 - b.y1, b.x0 - usable.x0};
  for (int v : d)
    if ((v != 0 || free_standing) && v < pass) return false;
  for (const IBox& o : placed)
    if (separation(b, o) < pass) return false;
  for (const IBox& k : keepouts)
    if (separation(b, k) < 1) return false;
  return true;
}

int draw_mm(Rng& rng, int lo, int hi) {
  return lo + floor_to(rng.uniform(0, hi - lo), 10);
}

/// One piece of `kind` drawn in the usable floor `u` (not yet checked).
std::optional<IPiece> draw_piece(Rng& rng, const std::string& kind, const IBox& u) {
  IPiece p{kind, 0, {}, {}};
  if (kind == "table") {
    int a = draw_mm(rng, 1200, 1800), b = draw_mm(rng, 700, 1000);
    double cx = rng.uniform(u.x0, u.x1), cy = rng.uniform(u.y0, u.y1);
    double th = rng.chance(0.4) ? rng.uniform(0.2, 1.37) : (rng.chance(0.5) ? 0.0 : M_PI / 2);
    const double cs = std::cos(th), sn = std::sin(th);
    const double hx[4] = {-0.5, 0.5, 0.5, -0.5}, hy[4] = {-0.5, -0.5, 0.5, 0.5};
    for (int k = 0; k < 4; ++k) {
      double x = hx[k] * a, y = hy[k] * b;
      p.poly.push_back({static_cast<int>(std::llround(cx + cs * x - sn * y)),
                        static_cast<int>(std::llround(cy + sn * x + cs * y))});
    }
  } else if (kind == "corner_desk") {
    int ax = draw_mm(rng, 1200, 1800), ay = draw_mm(rng, 1200, 1800), dp = draw_mm(rng, 600, 700);
    if (ax > u.w() || ay > u.h()) return std::nullopt;
    bool east = rng.chance(0.5), north = rng.chance(0.5);
    const int rx[6] = {0, ax, ax, dp, dp, 0}, ry[6] = {0, 0, dp, dp, ay, ay};
    for (int k = 0; k < 6; ++k)
      p.poly.push_back({east ? u.x1 - rx[k] : u.x0 + rx[k], north ? u.y1 - ry[k] : u.y0 + ry[k]});
  } else {
    int along = 0, depth = 0;
    if (kind == "bed") along = draw_mm(rng, 900, 1000), depth = draw_mm(rng, 1900, 2100);
    if (kind == "desk") along = draw_mm(rng, 1200, 1800), depth = draw_mm(rng, 600, 800);
    if (kind == "cabinet") along = draw_mm(rng, 800, 1600), depth = draw_mm(rng, 450, 600);
    if (kind == "shelf") along = draw_mm(rng, 1500, 3000), depth = draw_mm(rng, 300, 400);
    if (kind == "bench") along = draw_mm(rng, 1500, 2500), depth = draw_mm(rng, 400, 450);
    int side = rng.integer(0, 3);  // south, east, north, west
    bool horizontal = side == 0 || side == 2;
    int lo = horizontal ? u.x0 : u.y0, hi = horizontal ? u.x1 : u.y1;
    int across = horizontal ? u.h() : u.w();
    if (along > hi - lo || depth > across) return std::nullopt;
    int at;
    if (rng.chance(0.35))
      at = rng.chance(0.5) ? lo : hi - along;
    else
      at = lo + floor_to(rng.uniform(0, hi - lo - along), 50);
    IBox b;
    if (side == 0) b = {at, u.y0, at + along, u.y0 + depth};
    if (side == 2) b = {at, u.y1 - depth, at + along, u.y1};
    if (side == 1) b = {u.x1 - depth, at, u.x1, at + along};
    if (side == 3) b = {u.x0, at, u.x0 + depth, at + along};
    p.poly = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
  }
  p.bbox = bbox_of(p.poly);
  return p;
}

/// The outline of two rooms joined along a vertical wall (a left of b).
std::vector<IPoint> union_outline_vertical(const IBox& a, const IBox& b) {
  int c = a.x1;
  std::vector<IPoint> raw = {{a.x0, a.y0}, {c, a.y0}, {c, b.y0}, {b.x1, b.y0},
                             {b.x1, b.y1}, {c, b.y1}, {c, a.y1}, {a.x0, a.y1}};
  std::vector<IPoint> dedup;
  for (IPoint p : raw)
    if (dedup.empty() || p.x != dedup.back().x || p.y != dedup.back().y) dedup.push_back(p);
  std::vector<IPoint> out;  // without collinear middle vertices
  for (std::size_t i = 0; i < dedup.size(); ++i) {
    IPoint prev = dedup[(i + dedup.size() - 1) % dedup.size()],
           next = dedup[(i + 1) % dedup.size()];
    IPoint p = dedup[i];
    long long cr = static_cast<long long>(p.x - prev.x) * (next.y - prev.y) -
                   static_cast<long long>(p.y - prev.y) * (next.x - prev.x);
    if (cr != 0) out.push_back(p);
  }
  return out;
}

/// The outline of two rooms that share a wall.
std::vector<IPoint> union_outline(const IBox& a, const IBox& b, const Shared& s) {
  if (s.vertical)
    return a.x1 == s.line ? union_outline_vertical(a, b) : union_outline_vertical(b, a);
  auto tr = [](const IBox& x) { return IBox{x.y0, x.x0, x.y1, x.x1}; };
  std::vector<IPoint> out =
      a.y1 == s.line ? union_outline_vertical(tr(a), tr(b)) : union_outline_vertical(tr(b), tr(a));
  for (IPoint& p : out) std::swap(p.x, p.y);
  std::reverse(out.begin(), out.end());
  return out;
}

world::Polygon metres(const std::vector<IPoint>& poly) {
  world::Polygon out;
  for (IPoint p : poly) out.push_back(metres(p));
  return out;
}

void check_options(const MapOptions& o) {
  auto fail = [](const std::string& m) { throw std::invalid_argument("generate_map: " + m); };
  if (!(o.min_side > 0 && o.min_side <= o.max_side)) fail("need 0 < min_side <= max_side");
  if (o.min_room_side < 2 * o.footprint_radius + 1.0)
    fail("min_room_side is too small for the footprint");
  if (o.min_side < o.min_room_side) fail("min_side is below min_room_side");
  if (o.min_rooms < 1 || o.max_rooms < o.min_rooms) fail("need 1 <= min_rooms <= max_rooms");
  if (o.wall_thickness <= 0 || o.footprint_radius <= 0)
    fail("wall_thickness and footprint_radius must be positive");
  if (o.narrow_door_width < 2 * o.footprint_radius + 0.2)
    fail("narrow_door_width must leave the footprint 0.1 m either side");
  if (!(o.narrow_door_width <= o.min_door_width && o.min_door_width <= o.max_door_width))
    fail("need narrow_door_width <= min_door_width <= max_door_width");
  if (o.min_corridor_width > o.max_corridor_width)
    fail("need min_corridor_width <= max_corridor_width");
  for (const ClassSpec& c : o.classes) {
    double need = backends::default_shape(c.name).bounding_radius() + o.footprint_radius + 0.02;
    if (c.radius < need)
      fail("class '" + c.name + "': interaction radius " + fmt(c.radius) +
           " m leaves the robot no room beside the object (needs " + fmt(need) + " m)");
    if (c.min_count < 0 || c.max_count < c.min_count) fail("class '" + c.name + "': bad counts");
  }
}

}  // namespace

GeneratedMap generate_map(std::uint64_t seed, const MapOptions& o) {
  check_options(o);
  Rng rng(seed);
  const Units u(o);
  MapSummary sum;
  sum.seed = seed;
  sum.wall_thickness = u.t / 1000.0;
  sum.footprint_radius = u.fr / 1000.0;

  // 1. The building, its rooms and doors.
  Layout lay;
  std::vector<IDoor> doors;
  for (int attempt = 0;; ++attempt) {
    if (attempt == 100) throw std::logic_error("generate_map: no layout in 100 attempts");
    IBox building{0, 0, floor_to(rng.uniform(o.min_side, o.max_side) * 1000, 100),
                  floor_to(rng.uniform(o.min_side, o.max_side) * 1000, 100)};
    Topology topo = o.topology;
    if (topo == Topology::kAny) topo = rng.chance(0.5) ? Topology::kSplit : Topology::kCorridor;
    int target = rng.integer(o.min_rooms, o.max_rooms);
    std::optional<Layout> l = topo == Topology::kCorridor
                                  ? corridor_layout(rng, building, target, u, o)
                                  : split_layout(rng, building, target, u);
    if (!l) continue;
    sum.topology = topo;
    // Rooms in reading order from the south-west; the tree follows.
    std::vector<int> order(l->rooms.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const IBox &x = l->rooms[a].box, &y = l->rooms[b].box;
      return std::pair(x.y0, x.x0) < std::pair(y.y0, y.x0);
    });
    std::vector<int> rank(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = static_cast<int>(i);
    lay = Layout{l->building, {}, {}};
    for (int k : order) lay.rooms.push_back(l->rooms[k]);
    for (auto [a, b] : l->tree) lay.tree.push_back({rank[a], rank[b]});
    doors.clear();
    bool ok = true;
    for (auto [a, b] : lay.tree) {
      auto s = shared_wall(lay.rooms[a].box, lay.rooms[b].box);
      std::optional<IDoor> d = s ? make_door(rng, a, b, *s, u, o) : std::nullopt;
      if (!d) {
        ok = false;
        break;
      }
      doors.push_back(*d);
    }
    if (!ok) continue;
    break;
  }
  const int nrooms = static_cast<int>(lay.rooms.size());
  for (int a = 0; a < nrooms; ++a)
    for (int b = a + 1; b < nrooms; ++b) {
      auto s = shared_wall(lay.rooms[a].box, lay.rooms[b].box);
      if (!s || s->o1 - s->o0 < u.door_span()) continue;
      bool joined = std::any_of(doors.begin(), doors.end(), [&](const IDoor& d) {
        return (d.a == a && d.b == b) || (d.a == b && d.b == a);
      });
      if (joined || !rng.chance(o.extra_door_probability)) continue;
      if (std::optional<IDoor> d = make_door(rng, a, b, *s, u, o)) doors.push_back(*d);
    }
  sum.bounds = metres(lay.building);
  for (int r = 0; r < nrooms; ++r)
    sum.rooms.push_back(
        {"R" + std::to_string(r + 1), metres(lay.rooms[r].box), lay.rooms[r].corridor});
  for (const IDoor& d : doors) {
    MapSummary::Door sd;
    sd.room_a = d.a;
    sd.room_b = d.b;
    double mid = 0.5 * (d.lo + d.hi) / 1000.0, line = d.wall.line / 1000.0;
    sd.centre = d.wall.vertical ? world::Point{line, mid} : world::Point{mid, line};
    sd.vertical_wall = d.wall.vertical;
    sd.clear_width = (d.hi - d.lo - u.t) / 1000.0;
    sd.narrow = d.narrow;
    sum.doors.push_back(sd);
  }

  // 2. Furniture, room by room.
  const int ht = (u.t + 1) / 2, gap = 20;
  std::vector<IPiece> pieces;
  const std::vector<std::pair<std::string, int>> room_kinds = {
      {"bed", 2}, {"desk", 2}, {"cabinet", 2}, {"shelf", 1}, {"table", 2}, {"corner_desk", 1}};
  const std::vector<std::pair<std::string, int>> corridor_kinds = {{"bench", 2}, {"cabinet", 1}};
  for (int r = 0; r < nrooms; ++r) {
    const IBox& b = lay.rooms[r].box;
    IBox usable{b.x0 + ht + gap, b.y0 + ht + gap, b.x1 - ht - gap, b.y1 - ht - gap};
    std::vector<IBox> keepouts;
    for (std::size_t k = 0; k < doors.size(); ++k)
      if (doors[k].a == r || doors[k].b == r)
        keepouts.push_back(
            to_mm(door_keepout(sum.doors[k], sum.wall_thickness, sum.footprint_radius)));
    bool corridor = lay.rooms[r].corridor;
    const auto& kinds = corridor ? corridor_kinds : room_kinds;
    int cap =
        corridor
            ? std::min(2, static_cast<int>(o.furniture_density * std::max(b.w(), b.h()) / 8000))
            : std::min(o.max_furniture_per_room,
                       static_cast<int>(o.furniture_density * b.area() / 1e7));
    int count = rng.integer(0, cap);
    std::vector<IBox> placed;
    for (int n = 0; n < count; ++n) {
      for (int tries = 0; tries < 40; ++tries) {
        int total = 0;
        for (const auto& k : kinds) total += k.second;
        int pick = rng.integer(0, total - 1);
        std::string kind;
        for (const auto& k : kinds) {
          if (pick < k.second) {
            kind = k.first;
            break;
          }
          pick -= k.second;
        }
        std::optional<IPiece> p = draw_piece(rng, kind, usable);
        if (!p || !piece_ok(p->bbox, kind == "table", usable, placed, keepouts, u.pass)) continue;
        p->room = r;
        placed.push_back(p->bbox);
        pieces.push_back(*p);
        break;
      }
    }
  }

  // 3. The solids as text, the start, and the reachable floor; the furniture
  // of a room left with a pocket of floor the robot cannot reach goes.
  const std::vector<WallSeg> walls = wall_segments(lay, doors);
  auto solids_text = [&] {
    std::string t = "bounds: {min: [0, 0], max: [" + fmt_mm(lay.building.x1) + ", " +
                    fmt_mm(lay.building.y1) + "]}\nwall_thickness: " + fmt_mm(u.t) + "\nwalls:\n";
    for (const WallSeg& w : walls) {
      IPoint a = w.vertical ? IPoint{w.line, w.a} : IPoint{w.a, w.line};
      IPoint b = w.vertical ? IPoint{w.line, w.b} : IPoint{w.b, w.line};
      t += "  - line: [" + fmt_point(metres(a)) + ", " + fmt_point(metres(b)) + "]\n";
    }
    if (!pieces.empty()) t += "obstacles:\n";
    std::map<std::string, int> numbered;
    sum.furniture.clear();
    for (const IPiece& p : pieces) {
      std::string name = p.kind + "_" + std::to_string(++numbered[p.kind]);
      world::Polygon poly = metres(p.poly);
      t += "  - {name: " + name + ", polygon: " + fmt_polygon(poly) + "}   # in " +
           sum.rooms[p.room].name + "\n";
      sum.furniture.push_back({name, p.kind, p.room, poly});
    }
    return t;
  };
  std::vector<world::Box2> keepouts;
  for (const MapSummary::Door& d : sum.doors)
    keepouts.push_back(door_keepout(d, sum.wall_thickness, sum.footprint_radius));
  std::optional<world::Pose2> start;
  std::unique_ptr<world::World> world;
  std::unique_ptr<ReachGrid> grid;
  for (;;) {
    std::string text = "format: vrpc-map\nversion: 1\n" + solids_text() + "start: {x: 0, y: 0}\n";
    world::MapLoadOptions lo;
    lo.geometric_checks = false;
    world::MapParse mp = world::load_map(std::make_shared<SourceFile>("<generated>", text), lo);
    if (!mp.map)
      throw std::logic_error("generate_map: the generated solids do not load:\n" +
                             render_to_string(mp.diags));
    mp.map->robot.footprint_radius = sum.footprint_radius;
    if (!start) {
      // In the corridor when there is one, else in any room; clear of doorways.
      world::World w0(*mp.map);
      std::vector<int> cand;
      for (int r = 0; r < nrooms; ++r)
        if (sum.rooms[r].corridor) cand.push_back(r);
      if (cand.empty())
        for (int r = 0; r < nrooms; ++r) cand.push_back(r);
      std::size_t first = rng.index(cand.size());
      for (std::size_t k = 0; k < cand.size() && !start; ++k) {
        int r = cand[(first + k) % cand.size()];
        const world::Box2& b = sum.rooms[r].box;
        double m = 0.5 * sum.wall_thickness + sum.footprint_radius + 0.1;
        for (int t = 0; t < 200 && !start; ++t) {
          world::Point p = round_cm(
              {rng.uniform(b.min.x + m, b.max.x - m), rng.uniform(b.min.y + m, b.max.y - m)});
          if (w0.collision().disk_collides(p, sum.footprint_radius + 0.1)) continue;
          if (std::any_of(keepouts.begin(), keepouts.end(),
                          [&](const world::Box2& k) { return k.contains(p); }))
            continue;
          start = world::Pose2{p.x, p.y, std::round(rng.uniform(-M_PI, M_PI) * 100) / 100};
          sum.start_room = r;
        }
      }
      if (!start) throw std::logic_error("generate_map: no free start pose");
    }
    mp.map->robot.start = *start;
    grid.reset();
    world = std::make_unique<world::World>(std::move(*mp.map));
    grid = std::make_unique<ReachGrid>(*world);
    bool removed = false;
    for (int r = 0; r < nrooms; ++r) {
      const world::Box2& b = sum.rooms[r].box;
      double h = 0.5 * sum.wall_thickness;
      ReachGrid::Count c = grid->count({{b.min.x + h, b.min.y + h}, {b.max.x - h, b.max.y - h}});
      if (c.reached > 0 && c.unreached == 0) continue;
      auto before = pieces.size();
      pieces.erase(std::remove_if(pieces.begin(), pieces.end(),
                                  [&](const IPiece& p) { return p.room == r; }),
                   pieces.end());
      if (pieces.size() == before)
        throw std::logic_error("generate_map: seed " + std::to_string(seed) + ": room " +
                               sum.rooms[r].name + " has floor the robot cannot reach");
      removed = true;
    }
    if (!removed) break;
  }
  const std::string solids = solids_text();
  sum.start = *start;

  // 4. Prior instances, class by class; classes that get none are declared.
  std::vector<int> counts;
  for (const ClassSpec& c : o.classes) counts.push_back(rng.integer(c.min_count, c.max_count));
  for (;;) {
    int zero = static_cast<int>(std::count(counts.begin(), counts.end(), 0));
    std::vector<int> can_zero;
    for (std::size_t k = 0; k < counts.size(); ++k)
      if (counts[k] > 0 && o.classes[k].min_count == 0) can_zero.push_back(static_cast<int>(k));
    if (zero >= o.min_declared_only || can_zero.empty()) break;
    counts[can_zero[rng.index(can_zero.size())]] = 0;
  }
  Placer placer(sum, *grid);
  std::vector<Disc> discs;
  std::vector<int> living;  // rooms that are not corridors
  for (int r = 0; r < nrooms; ++r)
    if (!sum.rooms[r].corridor) living.push_back(r);
  for (std::size_t k = 0; k < o.classes.size(); ++k) {
    const ClassSpec& c = o.classes[k];
    double shape_r = backends::default_shape(c.name).bounding_radius();
    int placed = 0;
    for (int n = 0; n < counts[k]; ++n) {
      bool person = backends::is_person_class(c.name);
      int first = (person && !living.empty() && rng.chance(0.85))
                      ? living[rng.index(living.size())]
                      : static_cast<int>(rng.index(sum.rooms.size()));
      for (int j = 0; j < nrooms; ++j) {
        int r = (first + j) % nrooms;
        std::optional<world::Point> p = placer.sample(r, shape_r, c.radius, discs, rng);
        if (!p) continue;
        discs.push_back({*p, shape_r});
        sum.instances.push_back(
            {c.name + "_" + std::to_string(++placed), c.name, *p, c.radius, c.movable, r});
        break;
      }
    }
    if (placed == 0) sum.declared_classes.push_back(c.name);
  }

  // 5. Regions: one per room, then a doorway and a suite.
  for (int r = 0; r < nrooms; ++r)
    sum.regions.push_back({sum.rooms[r].name, "room", box_polygon(lay.rooms[r].box), {r}});
  if (!doors.empty() && rng.chance(o.overlap_region_probability)) {
    const IDoor& d = doors[rng.index(doors.size())];
    const IBox &a = lay.rooms[d.a].box, &b = lay.rooms[d.b].box;
    int lo = std::max(d.wall.o0, d.lo - 500), hi = std::min(d.wall.o1, d.hi + 500);
    IBox z;
    if (d.wall.vertical) {
      const IBox& left = a.x1 == d.wall.line ? a : b;
      const IBox& right = a.x1 == d.wall.line ? b : a;
      z = {std::max(d.wall.line - 1000, left.x0), lo, std::min(d.wall.line + 1000, right.x1), hi};
    } else {
      const IBox& low = a.y1 == d.wall.line ? a : b;
      const IBox& high = a.y1 == d.wall.line ? b : a;
      z = {lo, std::max(d.wall.line - 1000, low.y0), hi, std::min(d.wall.line + 1000, high.y1)};
    }
    sum.regions.push_back({"Z1", "doorway", box_polygon(z), {d.a, d.b}});
  }
  if (!doors.empty() && rng.chance(o.span_region_probability)) {
    const IDoor& d = doors[rng.index(doors.size())];
    sum.regions.push_back({"S1",
                           "suite",
                           metres(union_outline(lay.rooms[d.a].box, lay.rooms[d.b].box, d.wall)),
                           {std::min(d.a, d.b), std::max(d.a, d.b)}});
  }

  // 6. The file.
  int narrow = static_cast<int>(std::count_if(sum.doors.begin(), sum.doors.end(),
                                              [](const MapSummary::Door& d) { return d.narrow; }));
  std::string y;
  y += "# Generated by tests/support/map_generator.h from seed " + std::to_string(seed) + " (" +
       topology_name(sum.topology) + " topology): " + std::to_string(nrooms) + " rooms, " +
       std::to_string(sum.doors.size()) + " doors (" + std::to_string(narrow) + " narrow), " +
       std::to_string(sum.furniture.size()) + " furniture pieces, " +
       std::to_string(sum.instances.size()) + " prior instances.\n";
  y += "# The family: docs/GENERATED_WORLDS.md; the format: maps/README.md.\n";
  y += "format: vrpc-map\nversion: 1\nname: gen_" + std::to_string(seed) + "\n";
  y += solids;
  y += "regions:\n";
  for (const MapSummary::Region& r : sum.regions) {
    y += "  - {name: " + r.name + ", polygon: " + fmt_polygon(r.polygon) + "}";
    if (r.kind == "room" && sum.rooms[r.rooms[0]].corridor) y += "   # corridor";
    if (r.kind != "room") {
      y += "   # " + r.kind + ": " + sum.rooms[r.rooms[0]].name + " and " +
           sum.rooms[r.rooms[1]].name;
    }
    y += "\n";
  }
  if (!sum.instances.empty()) y += "objects:\n";
  for (const MapSummary::Instance& i : sum.instances)
    y += "  - {class: " + i.object_class + ", id: " + i.id +
         ", position: " + fmt_point(i.position) + ", radius: " + fmt(i.radius) +
         ", movable: " + (i.movable ? "true" : "false") + "}   # in " + sum.rooms[i.room].name +
         "\n";
  if (!sum.declared_classes.empty()) {
    y += "classes: [";
    for (std::size_t k = 0; k < sum.declared_classes.size(); ++k)
      y += (k ? ", " : "") + sum.declared_classes[k];
    y += "]   # no prior instance\n";
  }
  y += "robot: {footprint_radius: " + fmt(sum.footprint_radius) + "}\n";
  y += "start: {x: " + fmt(sum.start.x) + ", y: " + fmt(sum.start.y) +
       ", yaw: " + fmt(sum.start.yaw) + "}   # in " + sum.rooms[sum.start_room].name + "\n";
  return {std::move(y), std::move(sum)};
}

}  // namespace vrpc::gen
