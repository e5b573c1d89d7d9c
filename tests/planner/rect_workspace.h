// A small exact workspace for planner tests: axis-aligned rectangular regions
// (propositions) and rectangular obstacles inflated by a footprint radius.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "compiler/planner/workspace.h"

namespace vrpc::planner::testing {

struct Rect {
  double x0, y0, x1, y1;
  bool contains(Point p, double inflate = 0) const {
    return p.x >= x0 - inflate && p.x <= x1 + inflate && p.y >= y0 - inflate &&
           p.y <= y1 + inflate;
  }
};

/// Regions are rectangles named by their proposition; obstacles are
/// rectangles; the robot is a disc of radius `radius` (obstacles inflated by
/// it, as boxes: conservative at corners).
class RectWorkspace : public Workspace {
 public:
  RectWorkspace(Box bounds, std::vector<std::pair<ltl::Formula, Rect>> regions,
                std::vector<Rect> obstacles, double radius = 0.1)
      : bounds_(bounds), regions_(std::move(regions)), obstacles_(std::move(obstacles)),
        radius_(radius) {
    for (auto& [f, r] : regions_) props_.push_back(f);
  }

  const std::vector<ltl::Formula>& props() const override { return props_; }
  Box bounds() const override { return bounds_; }
  bool valid(Point p) const override {
    if (p.x < bounds_.min.x || p.y < bounds_.min.y || p.x > bounds_.max.x || p.y > bounds_.max.y)
      return false;
    for (const Rect& o : obstacles_)
      if (o.contains(p, radius_)) return false;
    return true;
  }
  bool valid(Point a, Point b) const override {
    for (const Rect& o : obstacles_) {
      Rect r{o.x0 - radius_, o.y0 - radius_, o.x1 + radius_, o.y1 + radius_};
      double t0, t1;
      if (clip(a, b, r, t0, t1)) return false;
    }
    return valid(a) && valid(b);
  }
  automata::Letter label(Point p) const override {
    automata::Letter l = 0;
    for (std::size_t i = 0; i < regions_.size(); ++i)
      if (regions_[i].second.contains(p)) l |= automata::Letter{1} << i;
    return l;
  }
  std::vector<LabelPiece> pieces(Point a, Point b) const override {
    std::vector<double> ts{0, 1};
    for (auto& [f, r] : regions_) {
      double t0, t1;
      if (clip(a, b, r, t0, t1)) {
        ts.push_back(t0);
        ts.push_back(t1);
      }
    }
    std::sort(ts.begin(), ts.end());
    std::vector<LabelPiece> out;
    for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
      if (ts[i + 1] - ts[i] < 1e-12) continue;
      automata::Letter l = label(lerp(a, b, (ts[i] + ts[i + 1]) / 2));
      if (!out.empty() && out.back().label == l)
        out.back().t1 = ts[i + 1];
      else
        out.push_back({ts[i], ts[i + 1], l});
    }
    return out;
  }
  std::optional<Point> sample_where(std::size_t prop, std::mt19937_64& rng) const override {
    const Rect& r = regions_.at(prop).second;
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 50; ++k) {
      Point p{r.x0 + u(rng) * (r.x1 - r.x0), r.y0 + u(rng) * (r.y1 - r.y0)};
      if (valid(p)) return p;
    }
    return std::nullopt;
  }

  /// Liang–Barsky: the parameter interval of a→b inside r, if non-empty.
  static bool clip(Point a, Point b, const Rect& r, double& t0, double& t1) {
    t0 = 0, t1 = 1;
    double dx = b.x - a.x, dy = b.y - a.y;
    double p[4] = {-dx, dx, -dy, dy};
    double q[4] = {a.x - r.x0, r.x1 - a.x, a.y - r.y0, r.y1 - a.y};
    for (int i = 0; i < 4; ++i) {
      if (p[i] == 0) {
        if (q[i] < 0) return false;
      } else {
        double t = q[i] / p[i];
        if (p[i] < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
      }
    }
    return t0 <= t1;
  }

 private:
  Box bounds_;
  std::vector<std::pair<ltl::Formula, Rect>> regions_;
  std::vector<Rect> obstacles_;
  double radius_;
  std::vector<ltl::Formula> props_;
};

}  // namespace vrpc::planner::testing
