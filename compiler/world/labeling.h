// The labeling function L(x) of the workspace over a chosen list of
// propositions, and its change points along a segment — what TL-RRT* needs
// to step the NBA along a straight motion.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "compiler/ltl/formula.h"
#include "compiler/world/world.h"

namespace vrpc::world {

/// A set of propositions as a bitmask: bit i is props[i] of the Labeling.
using Label = std::uint64_t;

/// One piece of a segment with a constant label: the label holds on the
/// open parameter interval from `t` to the next change's t (or 1).
struct LabelChange {
  double t = 0;     ///< segment parameter where this piece starts, in [0, 1)
  Label label = 0;  ///< the label on the piece
};

/// L(x) over a fixed list of (at most 64) propositions:
/// - a region proposition `A` (Formula::ap("A"), A a region of the map)
///   holds at x when x is inside (or on the boundary of) region A;
/// - an object proposition `obj` (Formula::ap("doctor"), a class of the map)
///   holds at x when some prior instance of class obj lies within its
///   interaction radius of x (closed disc);
/// - a bound object proposition `obj^B` (Formula::object("doctor", B)) holds
///   when such an instance also has its position satisfying the Boolean
///   region formula B (evaluated on the regions containing the instance).
/// A plain name that is both a region and a class cannot occur: the loader
/// rejects such maps.
class Labeling {
 public:
  /// Most propositions one Labeling handles (bits of a Label).
  static constexpr std::size_t kMaxProps = 64;

  /// Resolves `props` against `world` (kept by reference; it must outlive
  /// this). Throws std::invalid_argument for more than 64 propositions, a
  /// formula that is not an atomic proposition, an unknown region or class
  /// (the message lists the known names), or a bad binding.
  Labeling(const World& world, std::vector<ltl::Formula> props);

  /// The propositions, in bit order.
  const std::vector<ltl::Formula>& props() const { return props_; }
  /// The bit index of `p` in labels, or nullopt if p is not one of props().
  std::optional<std::size_t> index_of(ltl::Formula p) const;
  /// The mask with the bit of `p` (0 when p is not one of props()).
  Label mask_of(ltl::Formula p) const;

  /// L(x).
  Label label_at(Point x) const;
  /// The pieces of segment a→b with constant label, in order: the first has
  /// t = 0; each further entry is a point t in (0, 1) where L changes and the
  /// label after it. The change points are the exact crossings of the
  /// segment with region edges and interaction circles (computed in double
  /// precision); crossings that do not change the label are dropped. The
  /// label exactly at a change point is either neighbour's (boundaries have
  /// measure zero). A zero-length segment gives one piece.
  std::vector<LabelChange> label_changes(Point a, Point b) const;

  /// For a region proposition, its region; null for object propositions.
  const Region* region_of(std::size_t i) const { return resolved_.at(i).region; }
  /// For an object proposition, the prior instances that can make it true
  /// (class matches, position satisfies the binding); empty for regions.
  const std::vector<const ObjectInstance*>& instances_of(std::size_t i) const {
    return resolved_.at(i).objects;
  }
  /// A collision-free robot position where props()[i] holds, drawn with
  /// `rng`: uniform over the free part of the region, or over the free part
  /// of the interaction disc of a uniformly chosen qualifying instance.
  /// nullopt when the proposition holds nowhere (no qualifying instance) or
  /// `max_tries` draws found no free point. Goal biasing for TL-RRT*.
  std::optional<Point> sample_where(std::size_t i, std::mt19937_64& rng, int max_tries = 200) const;

 private:
  struct Prop {
    const Region* region = nullptr;              // region proposition
    Box2 box;                                    // region bounding box
    std::vector<const ObjectInstance*> objects;  // object proposition: qualifying instances
  };
  const World* world_;
  std::vector<ltl::Formula> props_;
  std::vector<Prop> resolved_;
};

/// One-shot L(x) (builds a Labeling; keep a Labeling for repeated queries).
Label label_at(const World& world, Point x, const std::vector<ltl::Formula>& props);
/// One-shot label_changes (builds a Labeling).
std::vector<LabelChange> label_changes(const World& world, Point a, Point b,
                                       const std::vector<ltl::Formula>& props);

}  // namespace vrpc::world
