#include "compiler/automata/degeneralize.h"

#include <deque>
#include <map>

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
  std::vector<std::vector<Marks>> edges(info.count);
  for (StateId s = 0; s < n; ++s)
    for (const TgbaEdge& e : a.out[s])
      if (info.scc_of[s] >= 0 && info.scc_of[s] == info.scc_of[e.dst])
        edges[info.scc_of[s]].push_back(e.acc);
  for (int c = 0; c < info.count; ++c) {
    std::vector<Marks>& es = edges[c];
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

}  // namespace

Nba degeneralize(const Tgba& a_in, const std::vector<unsigned>& order_in) {
  SccInfo info = compute_sccs(a_in);
  const Tgba& a = a_in;
  const std::vector<Marks> implied = implied_sets(a, info);
  std::vector<unsigned> order = order_in;
  if (order.empty())
    for (unsigned i = 0; i < a.num_sets; ++i) order.push_back(i);
  Nba r;
  r.aps = a.aps;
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
  std::map<std::pair<StateId, unsigned>, StateId> id;
  std::vector<std::pair<StateId, unsigned>> of;
  std::vector<int> cached(a.num_states(), -1);
  std::deque<StateId> todo;
  auto get = [&](StateId q, unsigned lvl) {
    auto [it, fresh] = id.emplace(std::make_pair(q, lvl), 0);
    if (fresh) {
      it->second = r.add_state(lvl == k);
      of.emplace_back(q, lvl);
      if (!a.names.empty()) r.names.push_back(a.names[q] + " @" + std::to_string(lvl));
      if (cached[q] < 0) cached[q] = static_cast<int>(lvl);
      todo.push_back(it->second);
    }
    return it->second;
  };
  auto entry_level = [&](StateId d) -> unsigned {
    if (!accepting_scc(d)) return 0;
    return cached[d] >= 0 ? static_cast<unsigned>(cached[d]) : k;
  };
  r.initial = get(a.initial, entry_level(a.initial));
  while (!todo.empty()) {
    StateId s = todo.front();
    todo.pop_front();
    auto [q, lvl] = of[s];
    for (const TgbaEdge& e : a.out[q]) {
      unsigned next;
      if (info.scc_of[e.dst] != info.scc_of[q] || !accepting_scc(e.dst)) {
        next = entry_level(e.dst);
      } else {
        next = lvl == k ? 0 : lvl;
        const Marks acc = e.acc | implied[info.scc_of[q]];
        while (next < k && (acc >> order[next] & 1)) ++next;
      }
      r.add_edge(s, get(e.dst, next), e.guard);
    }
  }
  return r;
}

}  // namespace vrpc::automata
