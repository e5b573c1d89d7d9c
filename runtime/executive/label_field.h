// The labeling function as the executive believes it: L(x) over the mission's
// propositions, three-valued, on every cell of the navigation grid and
// exactly at any point or along any segment. It is the runtime's one
// definition of "what letter will the robot read there", used by the router
// (routes in the product of the NBA with the grid), the navigation of a
// step, the shield and the Monte Carlo oracle.
//
// The semantics are the compiler's (world::Labeling, docs/BUNDLE.md): a
// region proposition holds inside (or on the boundary of) its region; an
// object proposition `obj^B` holds within the interaction radius (closed
// disc) of an instance of `obj` whose own position satisfies B. What the
// robot reads at run time is the *observed* label (Knowledge::observed_label):
// an object counts only when it is seen there. So before the robot gets
// somewhere, an object proposition of a believed instance *may* hold (it
// holds if the instance is really there and is seen), and one with no known
// instance may be found by searching an unsearched region.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/executive/knowledge.h"
#include "runtime/executive/mission_model.h"
#include "runtime/executive/nav_grid.h"

namespace vrpc::executive {

/// What is known of the label at one place.
struct PlaceLabel {
  /// Propositions that certainly hold: the region propositions there.
  Letter must = 0;
  /// Propositions that may hold: `must` and the object propositions of the
  /// believed (not missing) valid instances within their radius. This is the
  /// expected letter: the one read if every believed instance is there.
  Letter may = 0;
  /// Object propositions with no known valid instance (not missing) that a
  /// search here may find: the place is in an unsearched region and the
  /// proposition's binding holds here.
  Letter search_unknown = 0;
  /// Object propositions that a search here may find, known instances or
  /// not (unsearched region, binding holds).
  Letter search_any = 0;

  /// Field-wise equality.
  friend bool operator==(const PlaceLabel&, const PlaceLabel&) = default;
};

/// Calls `f(l)` for every letter l with must ⊆ l ⊆ may (every way the
/// believed instances there may turn out to be present or absent), up to
/// 2^10 of them; with more uncertain propositions, only the two extremes and
/// the letters one proposition away from them. Stops early when f returns false.
/// Returns false when some call returned false.
template <class F>
bool for_each_completion(const PlaceLabel& p, F&& f) {
  const Letter u = p.may & ~p.must;
  const int k = __builtin_popcountll(u);
  if (k <= 10) {
    // Enumerate the subsets of u.
    Letter s = 0;
    do {
      if (!f(p.must | s)) return false;
      s = (s - u) & u;
    } while (s != 0);
    return true;
  }
  if (!f(p.must) || !f(p.may)) return false;
  for (Letter b = u; b; b &= b - 1) {
    Letter bit = b & (~b + 1);
    if (!f(p.must | bit) || !f(p.may & ~bit)) return false;
  }
  return true;
}

/// The believed labeling on the grid and at points.
class LabelField {
 public:
  /// The static part (regions, bindings on the grid) from the mission's map;
  /// no instances until update(). `mission` and `grid` must outlive it.
  LabelField(const MissionModel& mission, const NavGrid& grid);

  /// Rebuilds the object and search parts from `knowledge`: the discs of its
  /// instances that are not missing, and the regions it has not searched.
  /// Returns whether any cell's label changed.
  bool update(const Knowledge& knowledge);

  /// The label at p, exactly (polygon containment, closed discs).
  PlaceLabel at(world::Point p) const;

  /// One piece of a segment with a constant label.
  struct Piece {
    double t = 0;      ///< segment parameter where the piece starts, in [0, 1)
    PlaceLabel label;  ///< the label inside the piece
  };
  /// The pieces of segment a→b with constant label, in order (the first at
  /// t = 0), split at the exact crossings with region edges and instance
  /// circles, as world::Labeling::label_changes does.
  std::vector<Piece> pieces(world::Point a, world::Point b) const;

  /// The label class of grid cell c (cells with equal labels share one).
  int class_of(int cell) const { return cell_class_[static_cast<std::size_t>(cell)]; }
  /// The label of class k.
  const PlaceLabel& label_of_class(int k) const { return classes_[static_cast<std::size_t>(k)]; }
  /// Number of classes.
  int num_classes() const { return static_cast<int>(classes_.size()); }
  /// The label of grid cell c.
  const PlaceLabel& label_of_cell(int cell) const { return label_of_class(class_of(cell)); }
  /// Whether the label is the same over the whole of cell c (at its centre
  /// and its four corners: no region edge or instance circle crosses it, to
  /// the grid's precision). A robot heading for a letter stops in a pure
  /// cell, where the exact label is the cell's.
  bool pure(int cell) const { return mixed_[static_cast<std::size_t>(cell)] == 0; }
  /// Changes each time update() changes a label (starts at 0).
  std::uint64_t version() const { return version_; }

  /// The believed instances (not missing) valid for object proposition
  /// `prop` whose disc contains p, nearest first.
  std::vector<const KnownInstance*> providers(int prop, world::Point p) const;
  /// The unsearched regions containing p in which a search for `prop` may
  /// find it (its binding holds at p), in map order.
  std::vector<const world::Region*> search_regions(int prop, world::Point p) const;

  /// The grid cells whose centre lies in region r (map order index).
  const std::vector<int>& region_cells(std::size_t r) const { return region_cells_[r]; }

  /// The mission.
  const MissionModel& mission() const { return mission_; }
  /// The grid.
  const NavGrid& grid() const { return grid_; }

 private:
  /// Whether object proposition `prop`'s binding holds at a place in the
  /// regions of `mask` (bit r = map region r).
  bool binding_holds(int prop, std::uint64_t mask) const;
  /// The map regions containing p as a mask.
  std::uint64_t regions_at(world::Point p) const;
  /// The label at p given the region mask there.
  PlaceLabel label_with(world::Point p, std::uint64_t mask) const;

  /// The region propositions that hold in the regions of `mask`.
  Letter region_bits(std::uint64_t mask) const;

  const MissionModel& mission_;
  const NavGrid& grid_;
  std::vector<int> region_prop_;             // per map region: its proposition index, or -1
  std::vector<std::uint64_t> cell_regions_;  // per cell: map regions containing its centre
  std::vector<std::vector<int>> region_cells_;
  std::vector<world::Box2> region_boxes_;
  std::vector<std::uint8_t> region_mixed_;  // per cell: a region edge crosses it
  std::vector<std::uint8_t> mixed_;         // per cell: region_mixed_ or an instance circle crosses it

  // Dynamic part (update()).
  struct Disc {
    world::Point centre;
    double radius = 0;
    Letter props = 0;  // the object propositions it provides
    int instance = -1;  // index in the knowledge's instances
  };
  std::vector<Disc> discs_;
  std::uint64_t searched_mask_ = 0;  // map regions searched
  Letter known_valid_ = 0;           // object propositions with a believed valid instance
  std::vector<PlaceLabel> classes_;
  std::vector<int> cell_class_;
  std::uint64_t version_ = 0;
  const Knowledge* knowledge_ = nullptr;
};

/// The most map regions the runtime's label field handles.
inline constexpr std::size_t kMaxRuntimeRegions = 64;

}  // namespace vrpc::executive
