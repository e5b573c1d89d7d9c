#include "verify/word_acceptance.h"

#include <deque>
#include <stdexcept>
#include <unordered_map>

#include "compiler/automata/bdd_dict.h"

namespace vrpc::verify {

using automata::Letter;
using automata::StateId;

namespace {

/// Evaluates a guard with a prepared map from BDD variable to truth value.
bool eval_with(const bdd& guard, const std::unordered_map<int, bool>& value) {
  bdd b = guard;
  while (b != bddtrue && b != bddfalse) {
    auto it = value.find(bdd_var(b));
    b = (it != value.end() && it->second) ? bdd_high(b) : bdd_low(b);
  }
  return b == bddtrue;
}

}  // namespace

bool eval_guard(const bdd& guard, const std::vector<ltl::Formula>& aps, Letter l) {
  std::unordered_map<int, bool> value;
  for (std::size_t i = 0; i < aps.size(); ++i) value[automata::bdd_var(aps[i])] = (l >> i) & 1U;
  return eval_with(guard, value);
}

bool accepts(const automata::Nba& a, const automata::LassoWord& w) {
  if (w.cycle.empty()) throw std::invalid_argument("accepts: the lasso word has an empty cycle");
  const std::size_t ns = a.num_states();
  if (ns == 0) return false;
  const std::size_t p = w.prefix.size(), n = p + w.cycle.size();
  auto succ = [&](std::size_t i) { return i + 1 < n ? i + 1 : p; };

  // Which edges are enabled at each position (evaluated once).
  std::vector<std::unordered_map<int, bool>> value(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < w.aps.size(); ++k)
      value[i][automata::bdd_var(w.aps[k])] = (w.at(i) >> k) & 1U;
  auto node = [&](std::size_t i, StateId q) { return i * ns + q; };
  std::vector<std::vector<std::size_t>> next(n * ns);
  for (std::size_t i = 0; i < n; ++i)
    for (StateId q = 0; q < ns; ++q)
      for (const automata::NbaEdge& e : a.out[q])
        if (eval_with(e.guard, value[i])) next[node(i, q)].push_back(node(succ(i), e.dst));

  // Reachable product nodes.
  std::vector<bool> reach(n * ns, false);
  std::deque<std::size_t> queue{node(0, a.initial)};
  reach[node(0, a.initial)] = true;
  while (!queue.empty()) {
    std::size_t x = queue.front();
    queue.pop_front();
    for (std::size_t y : next[x])
      if (!reach[y]) reach[y] = true, queue.push_back(y);
  }
  // A reachable accepting node on a cycle.
  std::vector<bool> seen(n * ns);
  for (std::size_t i = p; i < n; ++i)
    for (StateId q = 0; q < ns; ++q) {
      std::size_t start = node(i, q);
      if (!a.accepting[q] || !reach[start]) continue;
      seen.assign(n * ns, false);
      queue.assign(next[start].begin(), next[start].end());
      for (std::size_t y : next[start]) seen[y] = true;
      while (!queue.empty()) {
        std::size_t x = queue.front();
        queue.pop_front();
        if (x == start) return true;
        for (std::size_t y : next[x])
          if (!seen[y]) seen[y] = true, queue.push_back(y);
      }
    }
  return false;
}

}  // namespace vrpc::verify
