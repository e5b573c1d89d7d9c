#include "runtime/executive/label_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace vrpc::executive {

using world::Point;

namespace {

/// Evaluates a Boolean region formula on a region mask.
bool eval_on_mask(ltl::Formula f, std::uint64_t mask, const world::Map& map) {
  using ltl::Op;
  if (!f) return true;
  switch (f.kind()) {
    case Op::kTrue:
      return true;
    case Op::kFalse:
      return false;
    case Op::kAp: {
      for (std::size_t r = 0; r < map.regions.size(); ++r)
        if (map.regions[r].name == f.ap_name()) return (mask >> r) & 1;
      return false;
    }
    case Op::kNot:
      return !eval_on_mask(f[0], mask, map);
    case Op::kAnd:
      for (ltl::Formula c : f.children())
        if (!eval_on_mask(c, mask, map)) return false;
      return true;
    case Op::kOr:
      for (ltl::Formula c : f.children())
        if (eval_on_mask(c, mask, map)) return true;
      return false;
    case Op::kXor:
      return eval_on_mask(f[0], mask, map) != eval_on_mask(f[1], mask, map);
    case Op::kImplies:
      return !eval_on_mask(f[0], mask, map) || eval_on_mask(f[1], mask, map);
    case Op::kEquiv:
      return eval_on_mask(f[0], mask, map) == eval_on_mask(f[1], mask, map);
    default:
      return false;  // bindings are Boolean (checked when the bundle was loaded)
  }
}

/// Cells are labelled a hair off their centres and corners: maps give region
/// edges in round numbers, and a cell centred exactly on an edge shared by
/// two regions would read a letter (both regions) that holds nowhere but on
/// the edge itself.
const Point kNudge{1.2345e-7, 2.3456e-7};

struct LabelHash {
  std::size_t operator()(const PlaceLabel& l) const {
    std::uint64_t h = l.must * 0x9E3779B97F4A7C15ull;
    h ^= (l.may + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull;
    h ^= (l.search_unknown + 0x85EBCA77C2B2AE63ull) * 0x94D049BB133111EBull;
    h ^= (l.search_any + 0x27D4EB2F165667C5ull) * 0xD6E8FEB86659FD93ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

LabelField::LabelField(const MissionModel& mission, const NavGrid& grid)
    : mission_(mission), grid_(grid) {
  const world::Map& map = mission.world().map();
  if (map.regions.size() > kMaxRuntimeRegions)
    throw std::invalid_argument("the map has " + std::to_string(map.regions.size()) +
                                " regions; the runtime handles at most " +
                                std::to_string(kMaxRuntimeRegions));
  region_prop_.assign(map.regions.size(), -1);
  for (std::size_t i = 0; i < mission.props().size(); ++i) {
    const PropInfo& p = mission.props()[i];
    if (!p.is_region) continue;
    for (std::size_t r = 0; r < map.regions.size(); ++r)
      if (map.regions[r].name == p.region) region_prop_[r] = static_cast<int>(i);
  }
  const int n = grid.width() * grid.height();
  cell_regions_.assign(static_cast<std::size_t>(n), 0);
  region_cells_.resize(map.regions.size());
  for (std::size_t r = 0; r < map.regions.size(); ++r) {
    const world::Region& reg = map.regions[r];
    world::Box2 box = world::bounding_box(reg.polygon);
    region_boxes_.push_back(box);
    int c0 = grid.cell_of(box.min), c1 = grid.cell_of(box.max);
    int i0 = c0 % grid.width(), j0 = c0 / grid.width();
    int i1 = c1 % grid.width(), j1 = c1 / grid.width();
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        int c = j * grid.width() + i;
        if (mission.world().in_region(reg, grid.centre(c) + kNudge)) {
          cell_regions_[static_cast<std::size_t>(c)] |= std::uint64_t{1} << r;
          region_cells_[r].push_back(c);
        }
      }
  }
  // Region edges crossing cells: the region masks at the grid's vertices.
  {
    const int w = grid.width(), h = grid.height();
    const double r = grid.resolution();
    const Point o = grid.centre(0) - Point{0.5 * r, 0.5 * r};
    std::vector<std::uint64_t> vmask(static_cast<std::size_t>((w + 1) * (h + 1)));
    for (int j = 0; j <= h; ++j)
      for (int i = 0; i <= w; ++i)
        vmask[static_cast<std::size_t>(j * (w + 1) + i)] = regions_at(Point{o.x + i * r, o.y + j * r} + kNudge);
    region_mixed_.assign(static_cast<std::size_t>(n), 0);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const std::uint64_t m = cell_regions_[static_cast<std::size_t>(j * w + i)];
        for (int dj = 0; dj <= 1; ++dj)
          for (int di = 0; di <= 1; ++di)
            if (vmask[static_cast<std::size_t>((j + dj) * (w + 1) + i + di)] != m)
              region_mixed_[static_cast<std::size_t>(j * w + i)] = 1;
      }
    mixed_ = region_mixed_;
  }
  // Until update(): the region labels alone.
  cell_class_.assign(static_cast<std::size_t>(n), 0);
  std::unordered_map<std::uint64_t, int> by_mask;
  for (int c = 0; c < n; ++c) {
    std::uint64_t m = cell_regions_[static_cast<std::size_t>(c)];
    auto [it, fresh] = by_mask.try_emplace(m, static_cast<int>(classes_.size()));
    if (fresh) {
      PlaceLabel l;
      l.must = l.may = region_bits(m);
      classes_.push_back(l);
    }
    cell_class_[static_cast<std::size_t>(c)] = it->second;
  }
}

Letter LabelField::region_bits(std::uint64_t mask) const {
  Letter l = 0;
  for (std::uint64_t m = mask; m; m &= m - 1) {
    int r = __builtin_ctzll(m);
    if (region_prop_[static_cast<std::size_t>(r)] >= 0)
      l |= Letter{1} << region_prop_[static_cast<std::size_t>(r)];
  }
  return l;
}

bool LabelField::binding_holds(int prop, std::uint64_t mask) const {
  return eval_on_mask(mission_.props()[static_cast<std::size_t>(prop)].binding, mask,
                      mission_.world().map());
}

std::uint64_t LabelField::regions_at(Point p) const {
  std::uint64_t m = 0;
  const world::Map& map = mission_.world().map();
  for (std::size_t r = 0; r < map.regions.size(); ++r)
    if (region_boxes_[r].contains(p) && world::contains(map.regions[r].polygon, p))
      m |= std::uint64_t{1} << r;
  return m;
}

bool LabelField::update(const Knowledge& knowledge) {
  knowledge_ = &knowledge;
  const auto& props = mission_.props();
  const world::Map& map = mission_.world().map();
  // Discs of the believed instances and the propositions each provides.
  discs_.clear();
  known_valid_ = 0;
  const auto& insts = knowledge.instances();
  for (std::size_t k = 0; k < insts.size(); ++k) {
    const KnownInstance& inst = insts[k];
    if (inst.missing) continue;
    Letter pr = 0;
    for (std::size_t i = 0; i < props.size(); ++i)
      if (!props[i].is_region && knowledge.valid_for(static_cast<int>(i), inst))
        pr |= Letter{1} << i;
    if (!pr) continue;
    known_valid_ |= pr;
    discs_.push_back({inst.position, inst.radius, pr, static_cast<int>(k)});
  }
  searched_mask_ = 0;
  for (std::size_t r = 0; r < map.regions.size(); ++r)
    if (knowledge.searched(map.regions[r].name)) searched_mask_ |= std::uint64_t{1} << r;

  // Per cell: the disc propositions, then the class.
  const int n = grid_.width() * grid_.height();
  std::vector<Letter> disc_bits(static_cast<std::size_t>(n), 0);
  mixed_ = region_mixed_;
  const double half = 0.5 * grid_.resolution();
  for (const Disc& d : discs_) {
    Point lo{d.centre.x - d.radius - half, d.centre.y - d.radius - half};
    Point hi{d.centre.x + d.radius + half, d.centre.y + d.radius + half};
    int c0 = grid_.cell_of(lo), c1 = grid_.cell_of(hi);
    for (int j = c0 / grid_.width(); j <= c1 / grid_.width(); ++j)
      for (int i = c0 % grid_.width(); i <= c1 % grid_.width(); ++i) {
        int c = j * grid_.width() + i;
        Point q = grid_.centre(c) - d.centre;
        const bool in = world::dot(q, q) <= d.radius * d.radius;
        if (in) disc_bits[static_cast<std::size_t>(c)] |= d.props;
        for (double dx : {-half, half})
          for (double dy : {-half, half}) {
            Point corner{q.x + dx, q.y + dy};
            if ((world::dot(corner, corner) <= d.radius * d.radius) != in) mixed_[static_cast<std::size_t>(c)] = 1;
          }
      }
  }
  // Search bits depend on the region mask only: one evaluation per distinct mask.
  Letter object_props = 0;
  for (std::size_t i = 0; i < props.size(); ++i)
    if (!props[i].is_region) object_props |= Letter{1} << i;
  std::unordered_map<std::uint64_t, Letter> search_of_mask;
  auto search_bits = [&](std::uint64_t mask) {
    auto it = search_of_mask.find(mask);
    if (it != search_of_mask.end()) return it->second;
    Letter s = 0;
    if (mask & ~searched_mask_)
      for (Letter b = object_props; b; b &= b - 1) {
        int i = __builtin_ctzll(b);
        if (binding_holds(i, mask)) s |= Letter{1} << i;
      }
    search_of_mask.emplace(mask, s);
    return s;
  };
  std::vector<PlaceLabel> classes;
  std::vector<int> cell_class(static_cast<std::size_t>(n));
  std::unordered_map<PlaceLabel, int, LabelHash> index;
  for (int c = 0; c < n; ++c) {
    std::uint64_t m = cell_regions_[static_cast<std::size_t>(c)];
    PlaceLabel l;
    l.must = region_bits(m);
    l.may = l.must | disc_bits[static_cast<std::size_t>(c)];
    l.search_any = search_bits(m);
    l.search_unknown = l.search_any & ~known_valid_;
    auto [it, fresh] = index.try_emplace(l, static_cast<int>(classes.size()));
    if (fresh) classes.push_back(l);
    cell_class[static_cast<std::size_t>(c)] = it->second;
  }
  bool changed = classes.size() != classes_.size();
  for (int c = 0; c < n && !changed; ++c)
    changed = !(classes[static_cast<std::size_t>(cell_class[static_cast<std::size_t>(c)])] ==
                classes_[static_cast<std::size_t>(cell_class_[static_cast<std::size_t>(c)])]);
  classes_ = std::move(classes);
  cell_class_ = std::move(cell_class);
  if (changed) ++version_;
  return changed;
}

PlaceLabel LabelField::label_with(Point p, std::uint64_t mask) const {
  const auto& props = mission_.props();
  PlaceLabel l;
  l.must = region_bits(mask);
  l.may = l.must;
  for (const Disc& d : discs_) {
    Point q = p - d.centre;
    if (world::dot(q, q) <= d.radius * d.radius) l.may |= d.props;
  }
  if (mask & ~searched_mask_)
    for (std::size_t i = 0; i < props.size(); ++i)
      if (!props[i].is_region && binding_holds(static_cast<int>(i), mask))
        l.search_any |= Letter{1} << i;
  l.search_unknown = l.search_any & ~known_valid_;
  return l;
}

PlaceLabel LabelField::at(Point p) const {
  return label_with(p, regions_at(p));
}

std::vector<LabelField::Piece> LabelField::pieces(Point a, Point b) const {
  std::vector<double> ts;
  const world::Map& map = mission_.world().map();
  world::Box2 sb{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
  for (std::size_t r = 0; r < map.regions.size(); ++r) {
    const world::Box2& box = region_boxes_[r];
    if (sb.max.x < box.min.x || sb.min.x > box.max.x || sb.max.y < box.min.y || sb.min.y > box.max.y)
      continue;
    std::vector<double> c = world::segment_polygon_crossings(a, b, map.regions[r].polygon);
    ts.insert(ts.end(), c.begin(), c.end());
  }
  for (const Disc& d : discs_) {
    std::vector<double> c = world::segment_circle_crossings(a, b, d.centre, d.radius);
    ts.insert(ts.end(), c.begin(), c.end());
  }
  world::merge_parameters(ts, world::distance(a, b));
  ts.push_back(1);
  std::vector<Piece> out;
  double prev = 0;
  for (double t : ts) {
    if (t <= prev && !out.empty()) continue;
    PlaceLabel l = at(world::lerp(a, b, (prev + t) / 2));
    if (out.empty() || !(out.back().label == l)) out.push_back({prev, l});
    prev = t;
  }
  return out;
}

std::vector<const KnownInstance*> LabelField::providers(int prop, Point p) const {
  std::vector<std::pair<double, const KnownInstance*>> found;
  if (!knowledge_) return {};
  for (const Disc& d : discs_) {
    if (!((d.props >> prop) & 1)) continue;
    double dd = world::distance(p, d.centre);
    if (dd <= d.radius)
      found.push_back({dd, &knowledge_->instances()[static_cast<std::size_t>(d.instance)]});
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<const KnownInstance*> out;
  for (auto& f : found) out.push_back(f.second);
  return out;
}

std::vector<const world::Region*> LabelField::search_regions(int prop, Point p) const {
  std::vector<const world::Region*> out;
  std::uint64_t mask = regions_at(p);
  if (!binding_holds(prop, mask)) return out;
  const world::Map& map = mission_.world().map();
  for (std::uint64_t m = mask & ~searched_mask_; m; m &= m - 1)
    out.push_back(&map.regions[static_cast<std::size_t>(__builtin_ctzll(m))]);
  return out;
}

}  // namespace vrpc::executive
