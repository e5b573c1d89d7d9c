// A mission bundle made ready for execution: the map as a World, the NBA with
// plain cube guards (no BuDDy after loading, so runs may use threads), the
// propositions with their classes and bindings, and the planned subgoals.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/automata/guard.h"
#include "compiler/bundle/bundle.h"
#include "compiler/common/diagnostic.h"
#include "compiler/ltl/formula.h"
#include "compiler/world/world.h"

namespace vrpc::executive {

/// NBA state id.
using State = int;
/// A valuation of the mission's propositions: bit i = proposition i.
using Letter = automata::Letter;

/// A proposition as the runtime evaluates it.
struct PropInfo {
  std::string name;          ///< canonical name (`doctor^{B | C}`)
  bool is_region = false;    ///< a region name, else an object class
  std::string region;        ///< regions: the region name
  std::string object_class;  ///< objects: the class
  ltl::Formula binding;      ///< objects: region formula; null = anywhere
};

/// One NBA edge with its guard as cubes.
struct Edge {
  State dst = 0;              ///< target state
  automata::CubeGuard guard;  ///< letters that take it
};

/// The mission, loaded.
class MissionModel {
 public:
  /// The bundle as read.
  const bundle::Bundle& bundle() const { return bundle_; }
  /// The map the mission was planned on.
  const world::World& world() const { return *world_; }
  /// Shared ownership of the world (the backends keep it too).
  std::shared_ptr<const world::World> world_ptr() const { return world_; }
  /// Propositions in the NBA's AP order.
  const std::vector<PropInfo>& props() const { return props_; }
  /// Number of NBA states.
  int num_states() const { return static_cast<int>(out_.size()); }
  /// The initial state.
  State initial() const { return initial_; }
  /// Whether q is accepting.
  bool accepting(State q) const { return accepting_[q]; }
  /// The outgoing edges of q.
  const std::vector<Edge>& out(State q) const { return out_[q]; }
  /// The guard of q → r, or null when there is no such edge.
  const automata::CubeGuard* guard(State q, State r) const;
  /// Whether q is accepting with a true self-loop: once there, every
  /// continuation satisfies the task.
  bool accepting_sink(State q) const;
  /// Whether letter l takes q to r.
  bool takes(State q, State r, Letter l) const;
  /// The letter's propositions as `{a, b}`.
  std::string letter_to_string(Letter l) const;
  /// The index of proposition `name`, or -1.
  int prop_index(const std::string& name) const;

  /// A copy with its own World (rebuilt from the same map), for use on
  /// another thread: World's geometry kernels are not shared across threads.
  MissionModel with_own_world() const;

  /// Builds the model. `map_path` empty: the map path recorded in the bundle.
  /// Errors (bundle unreadable or invalid, map missing or not the one the
  /// bundle was planned on, HOA errors) go to `diags`; nullopt then.
  static std::optional<MissionModel> load(const std::string& bundle_path,
                                          const std::string& map_path, Diagnostics& diags);

 private:
  bundle::Bundle bundle_;
  std::shared_ptr<const world::World> world_;
  std::vector<PropInfo> props_;
  std::vector<std::vector<Edge>> out_;
  std::vector<bool> accepting_;
  State initial_ = 0;
};

}  // namespace vrpc::executive
