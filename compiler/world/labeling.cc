#include "compiler/world/labeling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "compiler/ltl/print.h"

namespace vrpc::world {
namespace {

bool segment_box_overlap(Point a, Point b, const Box2& box) {
  return std::max(a.x, b.x) >= box.min.x && std::min(a.x, b.x) <= box.max.x &&
         std::max(a.y, b.y) >= box.min.y && std::min(a.y, b.y) <= box.max.y;
}

}  // namespace

Labeling::Labeling(const World& world, std::vector<ltl::Formula> props)
    : world_(&world), props_(std::move(props)) {
  if (props_.size() > kMaxProps)
    throw std::invalid_argument("a labeling handles at most 64 propositions, got " +
                                std::to_string(props_.size()));
  const MapNames& names = world.names();
  for (ltl::Formula f : props_) {
    if (!f || f.kind() != ltl::Op::kAp)
      throw std::invalid_argument("labeling needs atomic propositions, got '" +
                                  (f ? ltl::to_string(f) : std::string("(null)")) + "'");
    const ltl::Proposition& p = f.prop();
    Prop r;
    if (p.is_bound_object()) {
      r.objects = world.instances(p.object_class, p.binding);
    } else if (const Region* reg = world.map().find_region(p.name)) {
      r.region = reg;
      r.box = bounding_box(reg->polygon);
    } else if (names.is_class(p.name)) {
      r.objects = world.instances(p.name);
    } else {
      std::string msg = names.unknown_name_message(p.name);
      throw std::invalid_argument(msg);
    }
    resolved_.push_back(std::move(r));
  }
}

std::optional<std::size_t> Labeling::index_of(ltl::Formula p) const {
  for (std::size_t i = 0; i < props_.size(); ++i)
    if (props_[i] == p) return i;
  return std::nullopt;
}

Label Labeling::mask_of(ltl::Formula p) const {
  std::optional<std::size_t> i = index_of(p);
  return i ? Label{1} << *i : 0;
}

Label Labeling::label_at(Point x) const {
  Label l = 0;
  for (std::size_t i = 0; i < resolved_.size(); ++i) {
    const Prop& p = resolved_[i];
    bool holds = false;
    if (p.region) {
      holds = p.box.contains(x) && contains(p.region->polygon, x);
    } else {
      for (const ObjectInstance* o : p.objects) {
        Point d = x - o->position;
        if (dot(d, d) <= o->radius * o->radius) {
          holds = true;
          break;
        }
      }
    }
    if (holds) l |= Label{1} << i;
  }
  return l;
}

std::vector<LabelChange> Labeling::label_changes(Point a, Point b) const {
  std::vector<double> ts;
  for (const Prop& p : resolved_) {
    if (p.region) {
      if (!segment_box_overlap(a, b, p.box)) continue;
      std::vector<double> c = segment_polygon_crossings(a, b, p.region->polygon);
      ts.insert(ts.end(), c.begin(), c.end());
    } else {
      for (const ObjectInstance* o : p.objects) {
        std::vector<double> c = segment_circle_crossings(a, b, o->position, o->radius);
        ts.insert(ts.end(), c.begin(), c.end());
      }
    }
  }
  merge_parameters(ts, distance(a, b));
  std::vector<LabelChange> out;
  double prev = 0;
  ts.push_back(1);
  for (double t : ts) {
    Label l = label_at(lerp(a, b, (prev + t) / 2));
    if (out.empty() || out.back().label != l) out.push_back({prev, l});
    prev = t;
  }
  return out;
}

std::optional<Point> Labeling::sample_where(std::size_t i, std::mt19937_64& rng,
                                            int max_tries) const {
  const Prop& p = resolved_.at(i);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < max_tries; ++k) {
    Point q;
    if (p.region) {
      q = {p.box.min.x + u(rng) * p.box.width(), p.box.min.y + u(rng) * p.box.height()};
      if (!contains(p.region->polygon, q)) continue;
    } else {
      if (p.objects.empty()) return std::nullopt;
      std::size_t j = std::uniform_int_distribution<std::size_t>(0, p.objects.size() - 1)(rng);
      const ObjectInstance* o = p.objects[j];
      double r = o->radius * std::sqrt(u(rng)), a = 2 * M_PI * u(rng);
      q = {o->position.x + r * std::cos(a), o->position.y + r * std::sin(a)};
    }
    if (world_->is_free(q)) return q;
  }
  return std::nullopt;
}

Label label_at(const World& world, Point x, const std::vector<ltl::Formula>& props) {
  return Labeling(world, props).label_at(x);
}

std::vector<LabelChange> label_changes(const World& world, Point a, Point b,
                                       const std::vector<ltl::Formula>& props) {
  return Labeling(world, props).label_changes(a, b);
}

}  // namespace vrpc::world
