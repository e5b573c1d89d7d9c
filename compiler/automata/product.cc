#include "compiler/automata/product.h"

#include <algorithm>
#include <deque>
#include <map>
#include <string>
#include <tuple>

namespace vrpc::automata {

Nba intersect(const Nba& a, const Nba& b) {
  Nba r;
  r.aps = a.aps;
  for (ltl::Formula p : b.aps)
    if (std::find(r.aps.begin(), r.aps.end(), p) == r.aps.end()) r.aps.push_back(p);
  if (a.num_states() == 0 || b.num_states() == 0) {
    // An automaton without states accepts nothing; so does the product.
    r.add_state(false);
    r.names.push_back("empty");
    return r;
  }
  using Key = std::tuple<StateId, StateId, int>;
  std::map<Key, StateId> id;
  std::deque<Key> queue;
  auto get = [&](const Key& k) {
    auto it = id.find(k);
    if (it != id.end()) return it->second;
    auto [p, q, c] = k;
    StateId s = r.add_state(c == 0 && a.accepting[p]);
    r.names.push_back(std::to_string(p) + "," + std::to_string(q) + "," + std::to_string(c));
    id.emplace(k, s);
    queue.push_back(k);
    return s;
  };
  r.initial = get({a.initial, b.initial, 0});
  while (!queue.empty()) {
    auto [p, q, c] = queue.front();
    queue.pop_front();
    StateId src = id.at({p, q, c});
    int next_c = c;
    if (c == 0 && a.accepting[p])
      next_c = 1;
    else if (c == 1 && b.accepting[q])
      next_c = 0;
    for (const NbaEdge& ea : a.out[p])
      for (const NbaEdge& eb : b.out[q]) {
        bdd g = ea.guard & eb.guard;
        if (g == bddfalse) continue;
        StateId dst = get({ea.dst, eb.dst, next_c});
        r.add_edge(src, dst, g);
      }
  }
  return r;
}

}  // namespace vrpc::automata
