// The product of the mission's NBA with the navigation grid, labelled by the
// LabelField: the one structure the executive routes, navigates, shields and
// judges outcomes in, and the Monte Carlo oracle's too.
//
// A node is (q, cell, fresh): NBA state q, the robot in the grid cell, and
// whether the letter read last differs from the cell's expected letter (just
// after an optimistic find, or at the start when the observed letter is not
// the expected one). Moving to a neighbouring cell whose expected letter is
// the current one reads nothing (letters are label changes, as in the
// compiler's words); moving to a cell with another expected letter reads it:
// the NBA moves to any successor on it. A cell may be entered only when every
// letter it may turn out to have (a believed instance there or not, see
// for_each_completion) leaves the NBA a live state: routes never count on an
// object being absent. An optimistic move reads the expected letter plus one
// object proposition a search there may find (exploration). The product's
// cells are those where the footprint fits (NavGrid::free_exact); searches
// take a mask of further closed cells (the grid's margin, obstacles).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runtime/executive/label_field.h"
#include "runtime/executive/mission_model.h"
#include "runtime/executive/nav_grid.h"

namespace vrpc::executive {

/// Which optimistic finds a search may plan with.
enum class SearchMode {
  kNone,     ///< the known world only
  kUnknown,  ///< also find object propositions that have no known valid instance (the paper's exploration)
  kAny,      ///< also find any object proposition in unsearched places
};

/// A node of the product.
struct ProductNode {
  State q = 0;         ///< NBA state
  int cell = 0;        ///< grid cell
  bool fresh = false;  ///< the next move reads a letter even if the cell's letter is unchanged
};

/// A letter read along a product path: where, the states before and after,
/// and the object proposition found by search there (-1: none).
struct ReadEvent {
  int index = 0;        ///< position in the path (the node reached by reading)
  State from = 0;       ///< state before
  State to = 0;         ///< state after
  int search_prop = -1; ///< the optimistic find, if any
};

/// A path in the product.
struct ProductPath {
  std::vector<ProductNode> nodes;  ///< from the start node to the goal node
  std::vector<ReadEvent> reads;    ///< every letter read along it, in order
  double cost = 0;                 ///< metres
};

/// The NBA over the field's label classes, and searches in the product.
class Product {
 public:
  /// `mission`, `field` and `grid` must outlive it; call refresh() after
  /// every field update.
  Product(const MissionModel& mission, const LabelField& field, const NavGrid& grid);

  /// Recomputes the per-class tables and the live states from the field.
  void refresh();
  /// The field version the tables were computed for.
  std::uint64_t version() const { return version_; }

  /// Whether an accepting cycle of the NBA is reachable from q through
  /// edges some letter of the map can take (false: q is dead).
  bool live(State q) const { return live_[static_cast<std::size_t>(q)]; }
  /// Whether letter l leaves some state of `states` a live successor.
  bool keeps_alive(const std::vector<State>& states, Letter l) const;
  /// The live successors of `states` on l (sorted, unique).
  std::vector<State> successors(const std::vector<State>& states, Letter l) const;
  /// Whether every letter a place of class k may have leaves q a live successor.
  bool safe(int k, State q) const { return tab(k, q).safe; }
  /// Whether q's self-loop holds on class k's expected letter (and k is safe from q).
  bool travel(int k, State q) const { return tab(k, q).safe && tab(k, q).loop; }
  /// safe() for any place label (computed, not tabled).
  bool label_safe(const PlaceLabel& p, State q) const;
  /// travel() for any place label.
  bool label_travel(const PlaceLabel& p, State q) const;
  /// Live successors of q on class k's expected letter (empty unless safe).
  const std::vector<State>& next(int k, State q) const { return tab(k, q).next; }

  /// The start of a search: the robot at `x` having read `letter` last, in
  /// one of `states` (the NBA runs alive on the executed word).
  struct Start {
    std::vector<State> states;  ///< candidate states (the first is preferred on ties)
    world::Point x;             ///< the robot
    Letter letter = 0;          ///< the letter read last (the observed label)
  };

  /// The cheapest path to the next accepting visit (a letter read into an
  /// accepting state), with optimistic finds as `mode` allows; `blocked`
  /// (optional, one byte per cell) closes cells for this search.
  std::optional<ProductPath> route_to_acceptance(const Start& s, SearchMode mode,
                                                 const std::vector<std::uint8_t>* blocked = nullptr);

  /// A goal for reach(): the letter that takes `from` to `to`, read in a
  /// cell `accept` allows (called with the cell and the optimistic
  /// proposition, -1 when the letter is the expected one).
  struct ReachGoal {
    State from = 0;  ///< the state the robot stays in until the goal letter
    State to = 0;    ///< the state the goal letter takes it to
    /// Search finds allowed for the goal letter (kNone: the expected letter only).
    SearchMode mode = SearchMode::kNone;
    /// Optional: restricts the object proposition found (-1: any the mode allows).
    int search_prop = -1;
  };
  /// The cheapest path that stays in `goal.from` (every letter read on the
  /// way keeps it by its self-loop) to a cell where a letter takes it to
  /// `goal.to`; `accept(cell, search_prop)` filters goal cells (null: any).
  /// When goal.to == goal.from, the goal is a letter read there that keeps
  /// it (a visit of an accepting state by its self-loop).
  std::optional<ProductPath> reach(const Start& s, const ReachGoal& goal,
                                   const std::function<bool(int cell, int search_prop)>& accept = {},
                                   const std::vector<std::uint8_t>* blocked = nullptr);

  /// The cheapest path that stays in state `q` (every letter read on the
  /// way keeps it by its self-loop) to a cell `goal` accepts.
  std::optional<ProductPath> travel(const Start& s, State q, const std::function<bool(int cell)>& goal,
                                    const std::vector<std::uint8_t>* blocked = nullptr);

  /// Whether an accepting lasso exists from the start with the finds `mode`
  /// allows: an accepting state whose self-loop holds where the robot can
  /// stay, or a cycle through an accepting visit.
  bool accepting_cycle_reachable(const Start& s, SearchMode mode);

  /// The start node of `s` for state q: the robot's free cell (nearest free
  /// within 0.6 m) and whether the last letter differs from its expected one;
  /// nullopt when no free cell is near.
  std::optional<ProductNode> start_node(const Start& s, State q) const;

  /// The grid.
  const NavGrid& grid() const { return grid_; }
  /// The field.
  const LabelField& field() const { return field_; }

 private:
  struct Entry {
    bool safe = false;
    bool loop = false;
    std::vector<State> next;                       // live successors on the expected letter
    std::vector<std::pair<State, int>> find_unknown;  // (state, prop) by a find of an unknown prop
    std::vector<std::pair<State, int>> find_any;      // (state, prop) by any find
  };
  const Entry& tab(int k, State q) const {
    return tab_[static_cast<std::size_t>(k) * static_cast<std::size_t>(nq_) + static_cast<std::size_t>(q)];
  }
  const std::vector<std::pair<State, int>>& finds(int k, State q, SearchMode m) const {
    static const std::vector<std::pair<State, int>> none;
    return m == SearchMode::kNone ? none : m == SearchMode::kUnknown ? tab(k, q).find_unknown : tab(k, q).find_any;
  }
  std::size_t node_id(const ProductNode& n) const {
    return ((static_cast<std::size_t>(n.q) * static_cast<std::size_t>(ncells_) +
             static_cast<std::size_t>(n.cell)) << 1) | (n.fresh ? 1u : 0u);
  }
  ProductNode node_of(std::size_t id) const {
    ProductNode n;
    n.fresh = id & 1;
    id >>= 1;
    n.cell = static_cast<int>(id % static_cast<std::size_t>(ncells_));
    n.q = static_cast<State>(id / static_cast<std::size_t>(ncells_));
    return n;
  }
  /// The generic search (Dial's buckets, integer costs of 1/10 cell):
  /// `expand(u, emit)` calls emit(v, cost, found_prop, is_goal) for each move.
  template <class Expand>
  std::optional<ProductPath> search(const std::vector<ProductNode>& starts, Expand&& expand,
                                    const std::vector<std::uint8_t>* blocked);

  const MissionModel& mission_;
  const LabelField& field_;
  const NavGrid& grid_;
  int nq_ = 0;
  int ncells_ = 0;
  std::vector<Entry> tab_;
  std::vector<bool> live_;
  std::uint64_t version_ = ~std::uint64_t{0};
  // Search buffers (reused).
  std::vector<std::int32_t> dist_;
  std::vector<std::int32_t> parent_;
  std::vector<std::int8_t> parent_find_;  // the proposition found on the move into a node, or -1
  std::vector<std::size_t> touched_;
  std::vector<std::uint8_t> escape_;  // blocked cells a search may cross to leave the obstacle it starts in
  std::vector<int> escape_cells_;      // the cells set in escape_
};

}  // namespace vrpc::executive
