#include "compiler/world/task_labeling.h"

#include <algorithm>

namespace vrpc::world {

bool binding_holds(ltl::Formula f, const std::vector<ltl::Formula>& props, Label l) {
  using ltl::Op;
  switch (f.kind()) {
    case Op::kTrue: return true;
    case Op::kFalse: return false;
    case Op::kAp:
      for (std::size_t i = 0; i < props.size(); ++i)
        if (props[i] == f) return (l >> i) & 1;
      return false;
    case Op::kNot: return !binding_holds(f[0], props, l);
    case Op::kAnd:
      for (std::size_t i = 0; i < f.size(); ++i)
        if (!binding_holds(f[i], props, l)) return false;
      return true;
    case Op::kOr:
      for (std::size_t i = 0; i < f.size(); ++i)
        if (binding_holds(f[i], props, l)) return true;
      return false;
    case Op::kXor: return binding_holds(f[0], props, l) != binding_holds(f[1], props, l);
    case Op::kImplies: return !binding_holds(f[0], props, l) || binding_holds(f[1], props, l);
    case Op::kEquiv: return binding_holds(f[0], props, l) == binding_holds(f[1], props, l);
    default: return false;  // bindings are Boolean (checked by the world)
  }
}

bool planned_by_exploration(const World& world, ltl::Formula p) {
  const ltl::Proposition& pr = p.prop();
  if (pr.is_bound_object()) return world.instances(pr.object_class, pr.binding).empty();
  if (world.map().find_region(pr.name)) return false;
  return world.instances(pr.name).empty();
}

TaskLabeling::TaskLabeling(const World& world, std::vector<ltl::Formula> props, bool explore)
    : world_(&world), priors_(world, std::move(props)) {
  if (!explore) return;
  std::vector<ltl::Formula> region_props;
  for (std::size_t i = 0; i < priors_.props().size(); ++i) {
    const ltl::Proposition& p = priors_.props()[i].prop();
    if (priors_.region_of(i) || !priors_.instances_of(i).empty()) continue;
    explore_mask_ |= Label{1} << i;
    ltl::Formula b = p.is_bound_object() ? p.binding : ltl::Formula::tt();
    bindings_.emplace_back(i, b);
    for (ltl::Formula r : ltl::atomic_propositions(b))
      if (std::find(region_props.begin(), region_props.end(), r) == region_props.end())
        region_props.push_back(r);
  }
  if (explore_mask_) areas_ = std::make_unique<Labeling>(world, region_props);
}

TaskLabeling::~TaskLabeling() = default;
TaskLabeling::TaskLabeling(TaskLabeling&&) noexcept = default;

Label TaskLabeling::relabel(Label real, Label regions) const {
  Label l = real & ~explore_mask_;
  for (const auto& [i, b] : bindings_)
    if (binding_holds(b, areas_->props(), regions)) l |= Label{1} << i;
  return l;
}

Label TaskLabeling::label_at(Point x) const {
  Label l = priors_.label_at(x);
  return explore_mask_ ? relabel(l, areas_->label_at(x)) : l;
}

std::vector<LabelChange> TaskLabeling::label_changes(Point a, Point b) const {
  std::vector<LabelChange> ch = priors_.label_changes(a, b);
  if (!explore_mask_) return ch;
  // Merge the change points of both labelings, relabel each piece, and
  // join neighbours that end up equal.
  std::vector<LabelChange> ar = areas_->label_changes(a, b);
  std::vector<double> ts;
  for (const auto& c : ch) ts.push_back(c.t);
  for (const auto& c : ar) ts.push_back(c.t);
  merge_parameters(ts, distance(a, b));
  std::vector<LabelChange> out;
  std::size_t i = 0, j = 0;
  for (double t : ts) {
    while (i + 1 < ch.size() && ch[i + 1].t <= t) ++i;
    while (j + 1 < ar.size() && ar[j + 1].t <= t) ++j;
    Label l = relabel(ch[i].label, ar[j].label);
    if (!out.empty() && out.back().label == l) continue;
    out.push_back({t, l});
  }
  return out;
}

std::optional<Point> TaskLabeling::sample_where(std::size_t prop, std::mt19937_64& rng,
                                                int max_tries) const {
  if (!exploring(prop)) return priors_.sample_where(prop, rng, max_tries);
  // Where the binding holds: try its regions, else the whole free space.
  for (const auto& [i, b] : bindings_) {
    if (i != prop) continue;
    std::vector<ltl::Formula> regions = ltl::atomic_propositions(b);
    const Box2 bb = world_->map().bounds;
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 2 * max_tries; ++k) {
      std::optional<Point> p;
      if (!regions.empty() && k % 2 == 0) {
        auto idx = areas_->index_of(regions[static_cast<std::size_t>(k / 2) % regions.size()]);
        if (idx) p = areas_->sample_where(*idx, rng, 20);
      } else {
        p = Point{bb.min.x + u(rng) * bb.width(), bb.min.y + u(rng) * bb.height()};
      }
      if (p && world_->is_free(*p) && ((label_at(*p) >> prop) & 1)) return p;
    }
  }
  return std::nullopt;
}

}  // namespace vrpc::world
