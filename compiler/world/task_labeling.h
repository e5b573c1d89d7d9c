// The labeling a mission is planned, checked and linted with: L(x) over the
// task's propositions, with the one definition of where a proposition that
// is planned by exploration may hold. The planner (WorldWorkspace), verify
// (bundle checks) and lint all label through this class, so they agree on
// every letter.
#pragma once

#include <memory>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "compiler/ltl/formula.h"
#include "compiler/world/labeling.h"
#include "compiler/world/world.h"

namespace vrpc::world {

/// Whether object proposition `p` is planned by exploration on `world`: it
/// is an object proposition (`water`, `doctor^{C}`) and no prior instance of
/// its class satisfies its binding (a class the map declares without
/// instances, or `doctor^{C}` when the only doctor is in B). Region
/// propositions never are. Throws std::invalid_argument for an unknown name.
bool planned_by_exploration(const World& world, ltl::Formula p);

/// Evaluates a binding (a Boolean formula over region names) on a letter
/// over `props`: a region holds when its bit is set; a region that is not
/// one of `props` is false.
bool binding_holds(ltl::Formula binding, const std::vector<ltl::Formula>& props, Label l);

/// L(x) over a task's propositions (at most 64), exploration included:
/// - a region or an object proposition with a qualifying prior instance
///   holds as world::Labeling says (inside the region; within the
///   interaction radius of a qualifying instance);
/// - a proposition planned by exploration (planned_by_exploration) holds
///   wherever its binding holds, everywhere when it is unbound: the robot
///   may find the object there, and the runtime looks for it. With
///   `explore` false it holds nowhere (the priors alone).
class TaskLabeling {
 public:
  /// Resolves `props` against `world` (which must outlive this). Throws
  /// std::invalid_argument as world::Labeling does.
  TaskLabeling(const World& world, std::vector<ltl::Formula> props, bool explore = true);
  ~TaskLabeling();
  TaskLabeling(TaskLabeling&&) noexcept;
  TaskLabeling& operator=(TaskLabeling&&) = delete;

  /// The propositions, in bit order.
  const std::vector<ltl::Formula>& props() const { return priors_.props(); }
  /// The bit index of `p`, or nullopt.
  std::optional<std::size_t> index_of(ltl::Formula p) const { return priors_.index_of(p); }
  /// L(x).
  Label label_at(Point x) const;
  /// The constant-label pieces of a→b, as world::Labeling::label_changes
  /// (the change points of the priors and of the exploring propositions'
  /// bindings merged; neighbours with equal labels joined).
  std::vector<LabelChange> label_changes(Point a, Point b) const;
  /// A collision-free position where props()[i] holds (goal biasing), or
  /// nullopt when it holds nowhere or no draw found one. For exploring
  /// propositions: drawn in the binding's regions or the whole free space.
  std::optional<Point> sample_where(std::size_t i, std::mt19937_64& rng, int max_tries = 200) const;

  /// Whether props()[i] is planned by exploration (always false when
  /// exploration is off).
  bool exploring(std::size_t i) const { return (explore_mask_ >> i) & 1; }
  /// The exploring propositions as a mask.
  Label exploring_mask() const { return explore_mask_; }
  /// The labeling of the prior instances alone (for naming targets).
  const Labeling& priors() const { return priors_; }
  /// The world.
  const World& world() const { return *world_; }

 private:
  Label relabel(Label real, Label regions) const;

  const World* world_;
  Labeling priors_;
  Label explore_mask_ = 0;
  // For exploring propositions: their bindings over the regions of `areas_`.
  std::unique_ptr<Labeling> areas_;
  std::vector<std::pair<std::size_t, ltl::Formula>> bindings_;  // (prop index, binding)
};

}  // namespace vrpc::world
