#include "compiler/automata/degeneralize.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>

#include "compiler/common/flat_map.h"
#include "compiler/common/scratch.h"

namespace vrpc::automata {

namespace {

/// Per SCC, the sets implied by another set (every edge of the SCC in i is
/// also in j, so a run staying in the SCC that visits i infinitely often
/// visits j too): they count as on every edge of the SCC, so the levels
/// skip them.
std::vector<Marks> implied_sets(const Tgba& a, const SccInfo& info) {
  const unsigned k = a.num_sets;
  std::vector<Marks> add(info.count, 0);
  if (k < 2) return add;
  const std::size_t n = a.num_states();
  Scratch scratch;
  std::pmr::vector<std::pmr::vector<Marks>> edges(info.count, scratch.get());
  for (StateId s = 0; s < n; ++s)
    for (const TgbaEdge& e : a.out[s])
      if (info.scc_of[s] >= 0 && info.scc_of[s] == info.scc_of[e.dst])
        edges[info.scc_of[s]].push_back(e.acc);
  for (int c = 0; c < info.count; ++c) {
    std::pmr::vector<Marks>& es = edges[c];
    if (es.empty()) continue;
    for (unsigned j = 0; j < k; ++j) {
      const Marks bj = Marks{1} << j;
      for (unsigned i = 0; i < k; ++i) {
        if (i == j) continue;
        const Marks bi = Marks{1} << i;
        bool i_full = true, implied = true;
        for (Marks m : es) {
          i_full = i_full && (m & bi);
          if ((m & bi) && !(m & bj)) implied = false;
        }
        if (implied && !i_full) {
          for (Marks& m : es) m |= bj;
          add[c] |= bj;
          break;
        }
      }
    }
  }
  return add;
}

/// Optional inputs and outputs of degen_core.
struct DegenIo {
  /// With `count`, only counts the states built per SCC (count[c]) and
  /// builds no edges.
  std::vector<std::size_t>* count = nullptr;
  /// Per state of the TGBA, the level to enter it at from another SCC (or
  /// as the initial state), -1 for the default.
  const std::vector<int>* entry = nullptr;
  /// Receives, per state of the TGBA, the highest level it got through an
  /// edge inside its SCC (-1 for none).
  std::vector<int>* internal = nullptr;
  /// Receives the (state, level) pairs states were entered at from another
  /// SCC or as the initial state.
  std::vector<std::pair<StateId, unsigned>>* entries = nullptr;
};

/// The degeneralization with, per SCC c of `info`, the order `orders[c]`
/// (`orders[c]` empty or c beyond `orders`: `order`).
Nba degen_core(const Tgba& a, const SccInfo& info, const std::vector<Marks>& implied,
               const std::vector<unsigned>& order, const std::vector<std::vector<unsigned>>& orders,
               const DegenIo& io = {}) {
  std::vector<std::size_t>* count = io.count;
  if (io.internal) io.internal->assign(a.num_states(), -1);
  auto order_of = [&](StateId q) -> const std::vector<unsigned>& {
    const int c = info.scc_of[q];
    if (c >= 0 && static_cast<std::size_t>(c) < orders.size() && !orders[c].empty())
      return orders[c];
    return order;
  };
  Nba r;
  r.aps = a.aps;
  r.out.reserve(a.num_states());  // at least one copy of each state
  const unsigned k = a.num_sets;
  if (k == 0) {
    for (StateId s = 0; s < a.num_states(); ++s) r.add_state(true);
    r.initial = a.initial;
    for (StateId s = 0; s < a.num_states(); ++s)
      for (const TgbaEdge& e : a.out[s]) r.add_edge(s, e.dst, e.guard);
    r.names = a.names;
    return r;
  }
  const Marks all = a.all_sets();
  auto accepting_scc = [&](StateId s) {
    int c = info.scc_of[s];
    return info.has_cycle[c] && (info.marks[c] & all) == all;
  };
  FlatMap<StateId> id(2 * a.num_states());  // (state << 32 | level) -> state of r
  Scratch scratch;
  std::pmr::vector<std::pair<StateId, unsigned>> of(scratch.get());
  std::pmr::vector<int> cached(a.num_states(), -1, scratch.get());
  std::pmr::deque<StateId> todo(scratch.get());
  auto get = [&](StateId q, unsigned lvl) {
    auto [slot, fresh] = id.try_emplace((std::uint64_t{q} << 32) | lvl, 0);
    if (fresh) {
      *slot = r.add_state(lvl == k);
      const StateId created = *slot;
      of.emplace_back(q, lvl);
      if (count) ++(*count)[info.scc_of[q]];
      if (!a.names.empty() && !count) r.names.push_back(a.names[q] + " @" + std::to_string(lvl));
      if (cached[q] < 0) cached[q] = static_cast<int>(lvl);
      todo.push_back(created);
      return created;
    }
    return *slot;
  };
  auto entry_level = [&](StateId d) -> unsigned {
    if (!accepting_scc(d)) return 0;
    if (io.entry && (*io.entry)[d] >= 0) return static_cast<unsigned>((*io.entry)[d]);
    return cached[d] >= 0 ? static_cast<unsigned>(cached[d]) : k;
  };
  const unsigned init_level = entry_level(a.initial);
  if (io.entries) io.entries->emplace_back(a.initial, init_level);
  r.initial = get(a.initial, init_level);
  while (!todo.empty()) {
    StateId s = todo.front();
    todo.pop_front();
    auto [q, lvl] = of[s];
    if (!count) r.out[s].reserve(a.out[q].size());
    for (const TgbaEdge& e : a.out[q]) {
      unsigned next;
      if (info.scc_of[e.dst] != info.scc_of[q] || !accepting_scc(e.dst)) {
        next = entry_level(e.dst);
        if (io.entries && accepting_scc(e.dst)) io.entries->emplace_back(e.dst, next);
      } else {
        next = lvl == k ? 0 : lvl;
        const Marks acc = e.acc | implied[info.scc_of[q]];
        const std::vector<unsigned>& o = order_of(q);
        while (next < k && (acc >> o[next] & 1)) ++next;
        if (io.internal)
          (*io.internal)[e.dst] = std::max((*io.internal)[e.dst], static_cast<int>(next));
      }
      const StateId d = get(e.dst, next);
      if (!count) r.add_edge(s, d, e.guard);
    }
  }
  return r;
}

/// degen_core twice: the second run enters each state at the highest level
/// the first one reached it at through an edge of its SCC (a state entered
/// from outside before its SCC's edges reach it at some level gets that
/// level, not a copy of its own: Spot's level cache, but knowing the
/// levels in advance).
Nba two_pass(const Tgba& a, const SccInfo& info, const std::vector<Marks>& implied,
             const std::vector<unsigned>& order, const std::vector<std::vector<unsigned>>& orders,
             std::vector<std::size_t>* count = nullptr) {
  std::vector<int> internal;
  std::vector<std::pair<StateId, unsigned>> entries;
  std::vector<std::size_t> scratch(count ? count->size() : 0);
  Nba first =
      degen_core(a, info, implied, order, orders,
                 {.count = count ? &scratch : nullptr, .internal = &internal, .entries = &entries});
  // The second run differs only when a state was entered at a level other
  // than the one its SCC's edges give it.
  const bool differs = std::any_of(entries.begin(), entries.end(), [&](const auto& p) {
    return internal[p.first] >= 0 && static_cast<unsigned>(internal[p.first]) != p.second;
  });
  if (!differs) {
    if (count) *count = std::move(scratch);
    return first;
  }
  return degen_core(a, info, implied, order, orders, {.count = count, .entry = &internal});
}

}  // namespace

Nba degeneralize(const Tgba& a, const std::vector<unsigned>& order_in) {
  SccInfo info = compute_sccs(a);
  const std::vector<Marks> implied = implied_sets(a, info);
  std::vector<unsigned> order = order_in;
  if (order.empty())
    for (unsigned i = 0; i < a.num_sets; ++i) order.push_back(i);
  return two_pass(a, info, implied, order, {});
}

std::optional<Nba> degeneralize_per_scc(const Tgba& a, std::size_t max_runs) {
  const unsigned k = a.num_sets;
  if (k < 2) return std::nullopt;
  SccInfo info = compute_sccs(a);
  const std::vector<Marks> implied = implied_sets(a, info);
  std::vector<unsigned> order;
  for (unsigned i = 0; i < k; ++i) order.push_back(i);
  // Per SCC, the sets some internal edge lacks (the others never stop a level).
  std::vector<Marks> lacking(info.count, 0);
  for (StateId s = 0; s < a.num_states(); ++s)
    for (const TgbaEdge& e : a.out[s])
      if (info.scc_of[s] >= 0 && info.scc_of[s] == info.scc_of[e.dst])
        lacking[info.scc_of[s]] |= a.all_sets() & ~(e.acc | implied[info.scc_of[s]]);
  // Per SCC, its candidate orders: every permutation of the sets it lacks
  // (in the first positions; the rest in increasing order).
  std::vector<std::vector<std::vector<unsigned>>> candidates(info.count);
  std::size_t runs = 0;
  bool choice = false;
  for (int c = 0; c < info.count; ++c) {
    const Marks all = a.all_sets();
    if (!info.has_cycle[c] || (info.marks[c] & all) != all) continue;
    std::vector<unsigned> sets, rest;
    for (unsigned j = 0; j < k; ++j) (lacking[c] >> j & 1 ? sets : rest).push_back(j);
    if (sets.size() < 2) continue;
    if (sets.size() > 4) return std::nullopt;  // 120 orders and more: not worth it
    do {
      std::vector<unsigned> o = sets;
      o.insert(o.end(), rest.begin(), rest.end());
      candidates[c].push_back(std::move(o));
    } while (std::next_permutation(sets.begin(), sets.end()));
    runs = std::max(runs, candidates[c].size());
    choice = true;
  }
  if (!choice || runs > max_runs) return std::nullopt;
  // Run i uses each SCC's i-th candidate (its first one when it has fewer);
  // each SCC keeps the candidate that gave it the fewest states.
  std::vector<std::vector<unsigned>> best(info.count);
  std::vector<std::size_t> best_count(info.count, SIZE_MAX);
  for (std::size_t i = 0; i < runs; ++i) {
    std::vector<std::vector<unsigned>> orders(info.count);
    for (int c = 0; c < info.count; ++c)
      if (!candidates[c].empty()) orders[c] = candidates[c][std::min(i, candidates[c].size() - 1)];
    std::vector<std::size_t> count(info.count, 0);
    two_pass(a, info, implied, order, orders, &count);
    for (int c = 0; c < info.count; ++c)
      if (!candidates[c].empty() && i < candidates[c].size() && count[c] < best_count[c]) {
        best_count[c] = count[c];
        best[c] = orders[c];
      }
  }
  return two_pass(a, info, implied, order, best);
}

}  // namespace vrpc::automata
