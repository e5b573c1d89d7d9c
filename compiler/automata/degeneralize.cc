#include "compiler/automata/degeneralize.h"

#include <deque>
#include <map>

namespace vrpc::automata {

Nba degeneralize(const Tgba& a, const std::vector<unsigned>& order_in) {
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
  SccInfo info = compute_sccs(a);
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
        while (next < k && (e.acc >> order[next] & 1)) ++next;
      }
      r.add_edge(s, get(e.dst, next), e.guard);
    }
  }
  return r;
}

}  // namespace vrpc::automata
