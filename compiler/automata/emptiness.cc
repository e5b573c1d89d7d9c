#include "compiler/automata/emptiness.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <deque>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "compiler/automata/bdd_dict.h"

namespace vrpc::automata {

namespace {

constexpr StateId kNone = std::numeric_limits<StateId>::max();

/// Tarjan's SCC decomposition of the part reachable from the initial state
/// (iterative). Returns per state its SCC index, or kNone when unreachable.
std::vector<StateId> reachable_sccs(const Nba& nba) {
  const std::size_t n = nba.num_states();
  std::vector<StateId> scc(n, kNone), index(n, kNone), low(n, 0);
  std::vector<bool> on_stack(n, false);
  std::vector<StateId> stack;
  std::vector<std::pair<StateId, std::size_t>> call;  // (state, next edge)
  StateId next_index = 0, next_scc = 0;
  auto visit = [&](StateId q) {
    index[q] = low[q] = next_index++;
    stack.push_back(q);
    on_stack[q] = true;
    call.emplace_back(q, 0);
  };
  visit(nba.initial);
  while (!call.empty()) {
    auto& [q, e] = call.back();
    if (e < nba.out[q].size()) {
      StateId d = nba.out[q][e++].dst;
      if (index[d] == kNone)
        visit(d);
      else if (on_stack[d])
        low[q] = std::min(low[q], index[d]);
      continue;
    }
    StateId done = q;
    call.pop_back();
    if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
    if (low[done] == index[done]) {
      StateId s;
      do {
        s = stack.back();
        stack.pop_back();
        on_stack[s] = false;
        scc[s] = next_scc;
      } while (s != done);
      ++next_scc;
    }
  }
  return scc;
}

/// A deterministic letter of `guard` over `aps`: follows the low branch
/// whenever it is satisfiable (as bdd_satone does), so propositions the
/// guard does not constrain, and those absent from it, are false.
Letter pick_letter(const bdd& guard, const std::unordered_map<int, std::size_t>& bit_of_var) {
  assert(guard != bddfalse);
  Letter l = 0;
  bdd b = guard;
  while (b != bddtrue) {
    int v = bdd_var(b);
    bdd lo = bdd_low(b);
    if (lo != bddfalse) {
      b = lo;
      continue;
    }
    auto it = bit_of_var.find(v);
    if (it == bit_of_var.end())
      throw std::invalid_argument("find_accepting_run: a guard uses proposition '" +
                                  bdd_var_ap(v).ap_name() + "', which is not in Nba::aps");
    l |= Letter{1} << it->second;
    b = bdd_high(b);
  }
  return l;
}

/// BFS from `from` to `to` (one or more edges) within states `allowed`;
/// returns the states from `from` up to (not including) `to`, or empty.
std::vector<StateId> bfs_path(const Nba& nba, StateId from, StateId to,
                              const std::vector<bool>& allowed, bool at_least_one_edge) {
  const std::size_t n = nba.num_states();
  std::vector<StateId> parent(n, kNone);
  std::vector<bool> seen(n, false);
  std::deque<StateId> queue{from};
  seen[from] = true;
  if (!at_least_one_edge && from == to) return {};
  while (!queue.empty()) {
    StateId q = queue.front();
    queue.pop_front();
    for (const NbaEdge& e : nba.out[q]) {
      if (!allowed[e.dst]) continue;
      if (e.dst == to) {
        std::vector<StateId> path{q};
        for (StateId p = q; p != from;) path.push_back(p = parent[p]);
        std::reverse(path.begin(), path.end());
        return path;
      }
      if (seen[e.dst]) continue;
      seen[e.dst] = true;
      parent[e.dst] = q;
      queue.push_back(e.dst);
    }
  }
  return {};
}

const bdd& guard_of(const Nba& nba, StateId src, StateId dst) {
  for (const NbaEdge& e : nba.out[src])
    if (e.dst == dst) return e.guard;
  assert(false && "no such edge");
  std::abort();
}

}  // namespace

std::optional<AcceptingRun> find_accepting_run(const Nba& nba) {
  const std::size_t n = nba.num_states();
  if (n == 0) return std::nullopt;
  assert(nba.initial < n && nba.accepting.size() == n);
  std::vector<StateId> scc = reachable_sccs(nba);
  // A state lies on a cycle iff its SCC has another state or it has a self-loop.
  std::vector<std::size_t> scc_size(n, 0);
  for (StateId q = 0; q < n; ++q)
    if (scc[q] != kNone) ++scc_size[scc[q]];
  auto on_cycle = [&](StateId q) {
    if (scc[q] == kNone) return false;
    if (scc_size[scc[q]] > 1) return true;
    for (const NbaEdge& e : nba.out[q])
      if (e.dst == q) return true;
    return false;
  };
  // Shortest prefix: BFS from the initial state to the first accepting state on a cycle.
  std::vector<bool> all(n, true);
  StateId target = kNone;
  {
    std::vector<bool> seen(n, false);
    std::deque<StateId> queue{nba.initial};
    seen[nba.initial] = true;
    while (!queue.empty() && target == kNone) {
      StateId q = queue.front();
      queue.pop_front();
      if (nba.accepting[q] && on_cycle(q)) {
        target = q;
        break;
      }
      for (const NbaEdge& e : nba.out[q])
        if (!seen[e.dst]) seen[e.dst] = true, queue.push_back(e.dst);
    }
  }
  if (target == kNone) return std::nullopt;

  AcceptingRun run;
  run.prefix = bfs_path(nba, nba.initial, target, all, false);
  std::vector<bool> same_scc(n, false);
  for (StateId q = 0; q < n; ++q) same_scc[q] = scc[q] == scc[target];
  run.cycle = bfs_path(nba, target, target, same_scc, true);
  assert(!run.cycle.empty());
  run.cycle.push_back(target);

  std::unordered_map<int, std::size_t> bit_of_var;
  for (std::size_t i = 0; i < nba.aps.size(); ++i) bit_of_var.emplace(bdd_var(nba.aps[i]), i);
  run.word.aps = nba.aps;
  for (std::size_t i = 0; i < run.prefix.size(); ++i) {
    StateId dst = i + 1 < run.prefix.size() ? run.prefix[i + 1] : target;
    run.word.prefix.push_back(pick_letter(guard_of(nba, run.prefix[i], dst), bit_of_var));
  }
  for (std::size_t i = 0; i + 1 < run.cycle.size(); ++i)
    run.word.cycle.push_back(
        pick_letter(guard_of(nba, run.cycle[i], run.cycle[i + 1]), bit_of_var));
  return run;
}

bool is_empty(const Nba& nba) {
  return !find_accepting_run(nba).has_value();
}

}  // namespace vrpc::automata
