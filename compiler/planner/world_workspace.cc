#include "compiler/planner/world_workspace.h"

#include <algorithm>

#include "compiler/ltl/formula.h"

namespace vrpc::planner {

namespace {

/// Evaluates a Boolean formula over region propositions on a label of
/// `areas` (bit = region holds).
bool eval(ltl::Formula f, const world::Labeling& areas, automata::Letter l) {
  using ltl::Op;
  switch (f.kind()) {
    case Op::kTrue: return true;
    case Op::kFalse: return false;
    case Op::kAp: return (l & areas.mask_of(f)) != 0;
    case Op::kNot: return !eval(f[0], areas, l);
    case Op::kAnd:
      for (std::size_t i = 0; i < f.size(); ++i)
        if (!eval(f[i], areas, l)) return false;
      return true;
    case Op::kOr:
      for (std::size_t i = 0; i < f.size(); ++i)
        if (eval(f[i], areas, l)) return true;
      return false;
    case Op::kXor: return eval(f[0], areas, l) != eval(f[1], areas, l);
    case Op::kImplies: return !eval(f[0], areas, l) || eval(f[1], areas, l);
    case Op::kEquiv: return eval(f[0], areas, l) == eval(f[1], areas, l);
    default: return false;  // bindings are Boolean (checked by the world)
  }
}

}  // namespace

WorldWorkspace::WorldWorkspace(const world::World& world, std::vector<ltl::Formula> props,
                               bool explore)
    : world_(world), labeling_(world, props) {
  if (!explore) return;
  std::vector<ltl::Formula> region_props;
  for (std::size_t i = 0; i < props.size(); ++i) {
    const ltl::Proposition& p = props[i].prop();
    if (labeling_.region_of(i) || !labeling_.instances_of(i).empty()) continue;
    explore_mask_ |= automata::Letter{1} << i;
    ltl::Formula b = p.is_bound_object() ? p.binding : ltl::Formula::tt();
    bindings_.emplace_back(i, b);
    for (ltl::Formula r : ltl::atomic_propositions(b))
      if (std::find(region_props.begin(), region_props.end(), r) == region_props.end())
        region_props.push_back(r);
  }
  if (explore_mask_) areas_ = std::make_unique<world::Labeling>(world, region_props);
}

automata::Letter WorldWorkspace::relabel(automata::Letter real, automata::Letter regions) const {
  automata::Letter l = real & ~explore_mask_;
  for (const auto& [i, b] : bindings_)
    if (eval(b, *areas_, regions)) l |= automata::Letter{1} << i;
  return l;
}

automata::Letter WorldWorkspace::label(Point p) const {
  automata::Letter l = labeling_.label_at(p);
  return explore_mask_ ? relabel(l, areas_->label_at(p)) : l;
}

std::vector<LabelPiece> WorldWorkspace::pieces(Point a, Point b) const {
  std::vector<world::LabelChange> ch = labeling_.label_changes(a, b);
  std::vector<LabelPiece> out;
  if (!explore_mask_) {
    out.reserve(ch.size());
    for (std::size_t i = 0; i < ch.size(); ++i)
      out.push_back({ch[i].t, i + 1 < ch.size() ? ch[i + 1].t : 1.0, ch[i].label});
    return out;
  }
  // Merge the change points of both labelings, relabel each piece, and
  // join neighbours that end up equal.
  std::vector<world::LabelChange> ar = areas_->label_changes(a, b);
  std::vector<double> ts;
  for (const auto& c : ch) ts.push_back(c.t);
  for (const auto& c : ar) ts.push_back(c.t);
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  std::size_t i = 0, j = 0;
  for (double t : ts) {
    while (i + 1 < ch.size() && ch[i + 1].t <= t) ++i;
    while (j + 1 < ar.size() && ar[j + 1].t <= t) ++j;
    automata::Letter l = relabel(ch[i].label, ar[j].label);
    if (!out.empty() && out.back().label == l) continue;
    if (!out.empty()) out.back().t1 = t;
    out.push_back({t, 1.0, l});
  }
  return out;
}

std::optional<Point> WorldWorkspace::sample_where(std::size_t prop, std::mt19937_64& rng) const {
  if (!exploring(prop)) return labeling_.sample_where(prop, rng);
  // Where the binding holds: try its regions, else the whole free space.
  for (const auto& [i, b] : bindings_) {
    if (i != prop) continue;
    std::vector<ltl::Formula> regions = ltl::atomic_propositions(b);
    Box bb = bounds();
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 400; ++k) {
      std::optional<Point> p;
      if (!regions.empty() && k % 2 == 0) {
        auto idx = areas_->index_of(regions[static_cast<std::size_t>(k / 2) % regions.size()]);
        if (idx) p = areas_->sample_where(*idx, rng, 20);
      } else {
        p = Point{bb.min.x + u(rng) * bb.width(), bb.min.y + u(rng) * bb.height()};
      }
      if (p && valid(*p) && ((label(*p) >> prop) & 1)) return p;
    }
  }
  return std::nullopt;
}

}  // namespace vrpc::planner
