#include "compiler/automata/nba.h"

#include <algorithm>

namespace vrpc::automata {

std::size_t Nba::num_edges() const {
  std::size_t n = 0;
  for (const auto& es : out) n += es.size();
  return n;
}

StateId Nba::add_state(bool acc) {
  out.emplace_back();
  accepting.push_back(acc);
  return static_cast<StateId>(out.size() - 1);
}

void Nba::add_edge(StateId src, StateId dst, const bdd& guard) {
  if (guard == bddfalse) return;
  auto& es = out.at(src);
  auto it = std::lower_bound(es.begin(), es.end(), dst,
                             [](const NbaEdge& e, StateId d) { return e.dst < d; });
  if (it != es.end() && it->dst == dst)
    it->guard |= guard;
  else if (it == es.end())
    es.emplace_back(dst, guard);  // in place (bdd has no move constructor)
  else
    es.insert(it, NbaEdge{dst, guard});
}

}  // namespace vrpc::automata
