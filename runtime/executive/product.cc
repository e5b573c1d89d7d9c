#include "runtime/executive/product.h"

#include <algorithm>
#include <climits>
#include <unordered_set>

namespace vrpc::executive {

using world::Point;

namespace {

constexpr int kStraight = 10;  // centimetres per straight move of a 0.1 m cell (scaled below)
constexpr int kDiagonal = 14;
constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kEscape = 0.8;  // metres a search may cross blocked cells to leave its start

/// Calls f(neighbour cell, cost) for the 8-neighbours of c where the
/// footprint fits (NavGrid::free_exact: callers close the cells within the
/// grid's margin with their `blocked` masks when they want it), no corner cutting.
template <class F>
void for_each_neighbour(const NavGrid& g, int c, F&& f) {
  const int w = g.width(), h = g.height();
  const int ci = c % w, cj = c / w;
  for (int k = 0; k < 8; ++k) {
    int i = ci + kDi[k], j = cj + kDj[k];
    if (i < 0 || j < 0 || i >= w || j >= h) continue;
    int nb = j * w + i;
    if (!g.free_exact(nb)) continue;
    if (k >= 4 && (!g.free_exact(cj * w + i) || !g.free_exact(j * w + ci))) continue;
    f(nb, k < 4 ? kStraight : kDiagonal);
  }
}


}  // namespace

Product::Product(const MissionModel& mission, const LabelField& field, const NavGrid& grid)
    : mission_(mission), field_(field), grid_(grid) {
  nq_ = mission.num_states();
  ncells_ = grid.width() * grid.height();
  refresh();
}

bool Product::keeps_alive(const std::vector<State>& states, Letter l) const {
  for (State q : states)
    for (const Edge& e : mission_.out(q))
      if (live_[static_cast<std::size_t>(e.dst)] && e.guard.holds(l)) return true;
  return false;
}

std::vector<State> Product::successors(const std::vector<State>& states, Letter l) const {
  std::vector<State> out;
  for (State q : states)
    for (const Edge& e : mission_.out(q))
      if (live_[static_cast<std::size_t>(e.dst)] && e.guard.holds(l)) out.push_back(e.dst);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void Product::refresh() {
  version_ = field_.version();
  const int nk = field_.num_classes();
  // Every letter some place of the map may have: completions, and finds.
  std::unordered_set<Letter> letters;
  for (int k = 0; k < nk; ++k) {
    const PlaceLabel& p = field_.label_of_class(k);
    for_each_completion(p, [&](Letter l) {
      letters.insert(l);
      return true;
    });
    for (Letter b = p.search_any; b; b &= b - 1) {
      Letter bit = b & (~b + 1);
      letters.insert(p.may | bit);
      letters.insert(p.must | bit);
    }
  }
  // Live states: those reaching an accepting cycle over edges some such letter takes.
  std::vector<std::vector<State>> succ(static_cast<std::size_t>(nq_));
  for (State q = 0; q < nq_; ++q)
    for (const Edge& e : mission_.out(q))
      for (Letter l : letters)
        if (e.guard.holds(l)) {
          succ[static_cast<std::size_t>(q)].push_back(e.dst);
          break;
        }
  // Tarjan's SCCs on the NBA (small: recursion is fine).
  std::vector<int> index(static_cast<std::size_t>(nq_), -1), low(static_cast<std::size_t>(nq_), 0),
      comp(static_cast<std::size_t>(nq_), -1);
  std::vector<State> stack;
  std::vector<bool> on(static_cast<std::size_t>(nq_), false);
  int counter = 0, ncomp = 0;
  std::function<void(State)> strong = [&](State v) {
    index[v] = low[v] = counter++;
    stack.push_back(v);
    on[v] = true;
    for (State w : succ[v]) {
      if (index[w] < 0) {
        strong(w);
        low[v] = std::min(low[v], low[w]);
      } else if (on[w]) {
        low[v] = std::min(low[v], index[w]);
      }
    }
    if (low[v] == index[v]) {
      State w;
      do {
        w = stack.back();
        stack.pop_back();
        on[w] = false;
        comp[w] = ncomp;
      } while (w != v);
      ++ncomp;
    }
  };
  for (State q = 0; q < nq_; ++q)
    if (index[q] < 0) strong(q);
  std::vector<bool> good(static_cast<std::size_t>(ncomp), false);
  for (State q = 0; q < nq_; ++q) {
    if (!mission_.accepting(q)) continue;
    for (State w : succ[q])
      if (comp[w] == comp[q]) good[static_cast<std::size_t>(comp[q])] = true;
  }
  live_.assign(static_cast<std::size_t>(nq_), false);
  // Backward closure: live if some successor is live or the state's own component is good.
  bool changed = true;
  for (State q = 0; q < nq_; ++q)
    if (good[static_cast<std::size_t>(comp[q])]) live_[q] = true;
  while (changed) {
    changed = false;
    for (State q = 0; q < nq_; ++q) {
      if (live_[q]) continue;
      for (State w : succ[q])
        if (live_[w]) {
          live_[q] = true;
          changed = true;
          break;
        }
    }
  }
  // Per class and state.
  tab_.assign(static_cast<std::size_t>(nk) * static_cast<std::size_t>(nq_), Entry{});
  for (int k = 0; k < nk; ++k) {
    const PlaceLabel& p = field_.label_of_class(k);
    for (State q = 0; q < nq_; ++q) {
      Entry& e = tab_[static_cast<std::size_t>(k) * static_cast<std::size_t>(nq_) + static_cast<std::size_t>(q)];
      const std::vector<State> self{q};
      e.safe = for_each_completion(p, [&](Letter l) { return keeps_alive(self, l); });
      if (!e.safe) continue;
      const automata::CubeGuard* loop = mission_.guard(q, q);
      e.loop = loop && loop->holds(p.may);
      e.next = successors(self, p.may);
      for (Letter b = p.search_any; b; b &= b - 1) {
        int prop = __builtin_ctzll(b);
        Letter bit = Letter{1} << prop;
        PlaceLabel found{p.must | bit, p.may | bit, 0, 0};
        if (!for_each_completion(found, [&](Letter l) { return keeps_alive(self, l); })) continue;
        for (State r : successors(self, p.may | bit)) {
          if (std::binary_search(e.next.begin(), e.next.end(), r)) continue;
          e.find_any.push_back({r, prop});
          if (p.search_unknown & bit) e.find_unknown.push_back({r, prop});
        }
      }
    }
  }
}

std::optional<ProductNode> Product::start_node(const Start& s, State q) const {
  std::optional<int> c = grid_.nearest_free(s.x, 0.6, {}, /*exact=*/true);
  if (!c) return std::nullopt;
  ProductNode n;
  n.q = q;
  n.cell = *c;
  n.fresh = field_.label_of_cell(*c).may != s.letter;
  return n;
}

bool Product::label_safe(const PlaceLabel& p, State q) const {
  const std::vector<State> self{q};
  return for_each_completion(p, [&](Letter l) { return keeps_alive(self, l); });
}

bool Product::label_travel(const PlaceLabel& p, State q) const {
  const automata::CubeGuard* loop = mission_.guard(q, q);
  return loop && loop->holds(p.may) && label_safe(p, q);
}

template <class Expand>
std::optional<ProductPath> Product::search(const std::vector<ProductNode>& starts, Expand&& expand,
                                           const std::vector<std::uint8_t>* blocked) {
  const std::size_t n = static_cast<std::size_t>(nq_) * static_cast<std::size_t>(ncells_) * 2;
  if (dist_.size() != n) {
    dist_.assign(n, INT_MAX);
    parent_.assign(n, -1);
    parent_find_.assign(n, -1);
    touched_.clear();
  } else {
    for (std::size_t id : touched_) dist_[id] = INT_MAX, parent_[id] = -1, parent_find_[id] = -1;
    touched_.clear();
  }
  // Dial's algorithm: buckets by cost modulo (largest move + 1).
  constexpr int kBuckets = kDiagonal + 1;
  std::vector<std::vector<std::size_t>> buckets(kBuckets);
  std::size_t queued = 0;
  for (const ProductNode& s : starts) {
    std::size_t id = node_id(s);
    if (dist_[id] == 0) continue;
    if (dist_[id] == INT_MAX) touched_.push_back(id);
    dist_[id] = 0;
    buckets[0].push_back(id);
    ++queued;
  }
  // A start inside a blocked cell (the robot closer to an obstacle than
  // its margin, an estimate that moved onto it): the blocked cells around it,
  // up to kEscape, may be crossed to get out; without this no way would
  // leave the start at all.
  for (int c : escape_cells_) escape_[static_cast<std::size_t>(c)] = 0;
  escape_cells_.clear();
  if (blocked) {
    if (escape_.size() != static_cast<std::size_t>(ncells_)) escape_.assign(static_cast<std::size_t>(ncells_), 0);
    const int reach = static_cast<int>(std::ceil(kEscape / grid_.resolution()));
    for (const ProductNode& s : starts) {
      if (!(*blocked)[static_cast<std::size_t>(s.cell)] || escape_[static_cast<std::size_t>(s.cell)]) continue;
      const int w = grid_.width(), si = s.cell % w, sj = s.cell / w;
      std::size_t head = escape_cells_.size();
      escape_[static_cast<std::size_t>(s.cell)] = 1;
      escape_cells_.push_back(s.cell);
      while (head < escape_cells_.size()) {
        const int c = escape_cells_[head++];
        for_each_neighbour(grid_, c, [&](int nb, int) {
          const std::size_t k = static_cast<std::size_t>(nb);
          if (escape_[k] || !(*blocked)[k]) return;
          if (std::abs(nb % w - si) > reach || std::abs(nb / w - sj) > reach) return;
          escape_[k] = 1;
          escape_cells_.push_back(nb);
        });
      }
    }
  }
  int best_goal = INT_MAX;
  std::size_t goal_from = 0, goal_to = 0;
  int goal_find = -1;
  for (int d = 0; queued > 0 && d < best_goal; ++d) {
    std::vector<std::size_t>& b = buckets[static_cast<std::size_t>(d % kBuckets)];
    for (std::size_t i = 0; i < b.size(); ++i) {
      std::size_t id = b[i];
      --queued;
      if (dist_[id] != d) continue;
      ProductNode u = node_of(id);
      expand(u, [&](const ProductNode& v, int cost, int find, bool goal) {
        if (blocked && (*blocked)[static_cast<std::size_t>(v.cell)] && !escape_[static_cast<std::size_t>(v.cell)])
          return;
        int nd = d + cost;
        if (goal) {
          if (nd < best_goal) best_goal = nd, goal_from = id, goal_to = node_id(v), goal_find = find;
          return;
        }
        std::size_t vid = node_id(v);
        if (nd >= dist_[vid]) return;
        if (dist_[vid] == INT_MAX) touched_.push_back(vid);
        dist_[vid] = nd;
        parent_[vid] = static_cast<std::int32_t>(id);
        parent_find_[vid] = static_cast<std::int8_t>(find);
        buckets[static_cast<std::size_t>(nd % kBuckets)].push_back(vid);
        ++queued;
      });
    }
    b.clear();
  }
  if (best_goal == INT_MAX) return std::nullopt;
  // Reconstruct: start ... goal_from, goal_to.
  std::vector<std::size_t> ids{goal_to};
  std::vector<int> finds{goal_find};
  for (std::int64_t v = static_cast<std::int64_t>(goal_from); v >= 0; v = parent_[static_cast<std::size_t>(v)]) {
    ids.push_back(static_cast<std::size_t>(v));
    finds.push_back(parent_find_[static_cast<std::size_t>(v)]);
  }
  std::reverse(ids.begin(), ids.end());
  std::reverse(finds.begin(), finds.end());
  ProductPath path;
  path.cost = best_goal * grid_.resolution() / kStraight;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    ProductNode v = node_of(ids[i]);
    path.nodes.push_back(v);
    if (i == 0) continue;
    const ProductNode& u = path.nodes[i - 1];
    bool read = u.q != v.q || u.fresh || v.fresh ||
                field_.label_of_cell(u.cell).may != field_.label_of_cell(v.cell).may;
    if (read) path.reads.push_back({static_cast<int>(i), u.q, v.q, finds[i]});
  }
  return path;
}

namespace {

}  // namespace

std::optional<ProductPath> Product::route_to_acceptance(const Start& s, SearchMode mode,
                                                        const std::vector<std::uint8_t>* blocked) {
  if (version_ != field_.version()) refresh();
  std::vector<ProductNode> starts;
  for (State q : s.states)
    if (std::optional<ProductNode> n = start_node(s, q)) starts.push_back(*n);
  auto expand = [&](const ProductNode& u, auto&& emit) {
    const Letter here = field_.label_of_cell(u.cell).may;
    for_each_neighbour(grid_, u.cell, [&](int c, int cost) {
      const int k = field_.class_of(c);
      const PlaceLabel& l = field_.label_of_class(k);
      if (!u.fresh && l.may == here) {
        emit(ProductNode{u.q, c, false}, cost, -1, false);
      } else {
        for (State r : next(k, u.q)) emit(ProductNode{r, c, false}, cost, -1, mission_.accepting(r));
      }
      for (auto [r, prop] : finds(k, u.q, mode))
        emit(ProductNode{r, c, true}, cost, prop, mission_.accepting(r));
    });
  };
  return search(starts, expand, blocked);
}

std::optional<ProductPath> Product::reach(const Start& s, const ReachGoal& g,
                                          const std::function<bool(int, int)>& accept,
                                          const std::vector<std::uint8_t>* blocked) {
  if (version_ != field_.version()) refresh();
  std::optional<ProductNode> start = start_node(s, g.from);
  if (!start) return std::nullopt;
  const State q = g.from;
  const bool self_goal = g.to == q;
  auto expand = [&](const ProductNode& u, auto&& emit) {
    const Letter here = field_.label_of_cell(u.cell).may;
    for_each_neighbour(grid_, u.cell, [&](int c, int cost) {
      const int k = field_.class_of(c);
      const PlaceLabel& l = field_.label_of_class(k);
      if (!u.fresh && l.may == here) {
        emit(ProductNode{q, c, false}, cost, -1, false);
      } else if (safe(k, q)) {
        const std::vector<State>& nx = next(k, q);
        const bool fires = std::binary_search(nx.begin(), nx.end(), g.to);
        const bool loops = tab(k, q).loop;
        if (fires && (!accept || accept(c, -1)))
          emit(ProductNode{g.to, c, false}, cost, -1, true);  // the goal letter
        else if (loops && !self_goal)
          emit(ProductNode{q, c, false}, cost, -1, false);  // travel: the self-loop keeps q
        else if (loops)
          emit(ProductNode{q, c, false}, cost, -1, false);  // travel past cells the goal does not accept
      }
      for (auto [r, prop] : finds(k, q, g.mode))
        if (r == g.to && (g.search_prop < 0 || g.search_prop == prop) && (!accept || accept(c, prop)))
          emit(ProductNode{r, c, true}, cost, prop, true);
    });
  };
  return search({*start}, expand, blocked);
}

std::optional<ProductPath> Product::travel(const Start& s, State q,
                                           const std::function<bool(int)>& goal,
                                           const std::vector<std::uint8_t>* blocked) {
  if (version_ != field_.version()) refresh();
  std::optional<ProductNode> start = start_node(s, q);
  if (!start) return std::nullopt;
  if (goal(start->cell)) {
    ProductPath p;
    p.nodes.push_back(*start);
    return p;
  }
  auto expand = [&](const ProductNode& u, auto&& emit) {
    const Letter here = field_.label_of_cell(u.cell).may;
    for_each_neighbour(grid_, u.cell, [&](int c, int cost) {
      const int k = field_.class_of(c);
      const PlaceLabel& l = field_.label_of_class(k);
      if ((!u.fresh && l.may == here) || travel(k, q)) emit(ProductNode{q, c, false}, cost, -1, goal(c));
    });
  };
  return search({*start}, expand, blocked);
}

bool Product::accepting_cycle_reachable(const Start& s, SearchMode mode) {
  if (version_ != field_.version()) refresh();
  // A hold at the start: an accepting state whose self-loop holds on the letter read last.
  for (State q : s.states) {
    const automata::CubeGuard* loop = mission_.guard(q, q);
    if (mission_.accepting(q) && loop && loop->holds(s.letter)) return true;
  }
  std::vector<ProductNode> starts;
  for (State q : s.states)
    if (std::optional<ProductNode> n = start_node(s, q)) starts.push_back(*n);
  if (starts.empty()) return false;
  // Successors of a node, with whether the move is a visit (a read into an accepting state).
  auto successors_of = [&](const ProductNode& u, std::vector<std::pair<std::size_t, bool>>& out) {
    out.clear();
    const Letter here = field_.label_of_cell(u.cell).may;
    for_each_neighbour(grid_, u.cell, [&](int c, int) {
      const int k = field_.class_of(c);
      const PlaceLabel& l = field_.label_of_class(k);
      if (!u.fresh && l.may == here) {
        out.push_back({node_id(ProductNode{u.q, c, false}), false});
      } else {
        for (State r : next(k, u.q)) out.push_back({node_id(ProductNode{r, c, false}), mission_.accepting(r)});
      }
      for (auto [r, prop] : finds(k, u.q, mode))
        out.push_back({node_id(ProductNode{r, c, true}), mission_.accepting(r)});
    });
  };
  // Iterative Tarjan over the reachable product; an SCC holding a visit edge
  // (both ends in it) is an accepting cycle; a reachable hold node is one too.
  const std::size_t n = static_cast<std::size_t>(nq_) * static_cast<std::size_t>(ncells_) * 2;
  std::vector<std::int32_t> index(n, -1), low(n, 0);
  std::vector<std::uint8_t> on(n, 0);
  std::vector<std::size_t> stack;
  struct Frame {
    std::size_t id;
    std::vector<std::pair<std::size_t, bool>> succ;
    std::size_t next = 0;
  };
  std::int32_t counter = 0;
  std::vector<std::int32_t> comp(n, -1);
  std::int32_t ncomp = 0;
  std::vector<std::pair<std::size_t, std::size_t>> visits;  // visit edges seen
  for (const ProductNode& s0 : starts) {
    std::size_t root = node_id(s0);
    if (index[root] >= 0) continue;
    std::vector<Frame> frames;
    auto open = [&](std::size_t id) {
      index[id] = low[id] = counter++;
      stack.push_back(id);
      on[id] = 1;
      Frame f;
      f.id = id;
      ProductNode u = node_of(id);
      // A hold: accepting, not fresh, its self-loop holds on the cell's letter.
      if (!u.fresh && mission_.accepting(u.q)) {
        const automata::CubeGuard* loop = mission_.guard(u.q, u.q);
        if (loop && loop->holds(field_.label_of_cell(u.cell).may)) return false;
      }
      successors_of(u, f.succ);
      frames.push_back(std::move(f));
      return true;
    };
    if (!open(root)) return true;
    while (!frames.empty()) {
      Frame& f = frames.back();
      if (f.next < f.succ.size()) {
        auto [w, visit] = f.succ[f.next++];
        if (visit) visits.push_back({f.id, w});
        if (index[w] < 0) {
          if (!open(w)) return true;
        } else if (on[w]) {
          low[f.id] = std::min(low[f.id], index[w]);
        }
        continue;
      }
      std::size_t v = f.id;
      frames.pop_back();
      if (!frames.empty()) low[frames.back().id] = std::min(low[frames.back().id], low[v]);
      if (low[v] == index[v]) {
        std::size_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on[w] = 0;
          comp[w] = ncomp;
        } while (w != v);
        ++ncomp;
      }
    }
  }
  for (auto [a, b] : visits)
    if (comp[a] >= 0 && comp[a] == comp[b]) return true;
  return false;
}

}  // namespace vrpc::executive
