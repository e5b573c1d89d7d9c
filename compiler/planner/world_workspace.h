// The planner's Workspace over a loaded map: compiler/world's collision
// model and task labeling (exploration included) behind the interface
// TL-RRT* uses.
#pragma once

#include <vector>

#include "compiler/planner/workspace.h"
#include "compiler/world/task_labeling.h"
#include "compiler/world/world.h"

namespace vrpc::planner {

/// A Workspace backed by a world::World (which must outlive it).
///
/// Labels come from world::TaskLabeling, the one definition shared with
/// verify and lint: an object proposition with no qualifying prior instance
/// (`water` on a map that only declares the class, `doctor^{C}` when the
/// only known doctor is in B) is planned by exploration — taken to hold
/// wherever its binding holds (everywhere when unbound), so the plan heads
/// for where the object may be and the runtime looks for it. With `explore`
/// false such a proposition holds nowhere. exploring(i) tells which
/// propositions are planned that way.
class WorldWorkspace : public Workspace {
 public:
  /// Labels over `props` (e.g. an Nba's aps). Throws std::invalid_argument
  /// naming an unknown region or class (world::Labeling's message).
  WorldWorkspace(const world::World& world, std::vector<ltl::Formula> props,
                 bool explore = true);

  const std::vector<ltl::Formula>& props() const override { return labeling_.props(); }
  Box bounds() const override { return world_.map().bounds; }
  bool valid(Point p) const override { return world_.is_free(p); }
  bool valid(Point a, Point b) const override { return world_.is_motion_free(a, b); }
  automata::Letter label(Point p) const override { return labeling_.label_at(p); }
  std::vector<LabelPiece> pieces(Point a, Point b) const override;
  std::optional<Point> sample_where(std::size_t prop, std::mt19937_64& rng) const override {
    return labeling_.sample_where(prop, rng);
  }

  /// Whether proposition i is planned by exploration (no qualifying instance).
  bool exploring(std::size_t i) const { return labeling_.exploring(i); }
  /// The labeling function over the real priors (for naming targets).
  const world::Labeling& labeling() const { return labeling_.priors(); }
  /// The task labeling the planner reads (exploration included).
  const world::TaskLabeling& task_labeling() const { return labeling_; }
  /// The world.
  const world::World& world() const { return world_; }

 private:
  const world::World& world_;
  world::TaskLabeling labeling_;
};

}  // namespace vrpc::planner
