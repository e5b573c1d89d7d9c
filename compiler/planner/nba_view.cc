#include "compiler/planner/nba_view.h"

#include <algorithm>
#include <deque>
#include <random>

namespace vrpc::planner {

NbaView::NbaView(const automata::Nba& nba, const Workspace& ws)
    : initial_(nba.initial), accepting_(nba.accepting), edges_(nba.num_states()) {
  // Which propositions can hold somewhere (probe each once).
  std::mt19937_64 probe(0);
  std::vector<bool> can_hold(ws.props().size());
  for (std::size_t i = 0; i < ws.props().size(); ++i)
    can_hold[i] = ws.sample_where(i, probe).has_value();
  for (automata::StateId q = 0; q < nba.num_states(); ++q) {
    for (const automata::NbaEdge& e : nba.out[q]) {
      Edge v{e.dst, automata::cube_guard(e.guard, ws.props()), false, false};
      for (const automata::Cube& c : v.guard.cubes) {
        bool ok = true;
        for (std::size_t i = 0; i < can_hold.size(); ++i)
          if ((c.pos >> i & 1) && !can_hold[i]) ok = false;
        if (!ok) continue;
        v.possible = true;
        if (c.pos == 0) {  // only negations: nearly always satisfiable somewhere
          v.likely = true;
          continue;
        }
        // Look for a witness point where the whole cube holds.
        for (std::size_t i = 0; i < can_hold.size() && !v.likely; ++i) {
          if (!(c.pos >> i & 1)) continue;
          for (int k = 0; k < 24 && !v.likely; ++k)
            if (auto p = ws.sample_where(i, probe)) v.likely = c.holds(ws.label(*p));
          break;  // sampling where one positive proposition holds suffices
        }
      }
      edges_[q].push_back(std::move(v));
    }
  }
  // Recurrent accepting states: accepting and on a cycle of possible edges.
  for (automata::StateId f = 0; f < num_states(); ++f) {
    if (!accepting_[f]) continue;
    std::vector<int> d = bfs({f}, false);
    bool cycle = false;
    for (const Edge& e : edges_[f])
      if (e.possible && d[e.dst] != kUnreachable) cycle = true;
    if (cycle) recurrent_.push_back(f);
  }
  to_acc_ = bfs(recurrent_, false);
  bias_acc_ = bfs(recurrent_, true);
  for (automata::StateId q = 0; q < num_states(); ++q)
    if (bias_acc_[q] == kUnreachable) bias_acc_[q] = to_acc_[q];
}

std::vector<int> NbaView::bfs(const std::vector<automata::StateId>& targets,
                              bool likely_only) const {
  std::vector<std::vector<automata::StateId>> rev(num_states());
  for (automata::StateId q = 0; q < num_states(); ++q)
    for (const Edge& e : edges_[q])
      if (likely_only ? e.likely : e.possible) rev[e.dst].push_back(q);
  std::vector<int> d(num_states(), kUnreachable);
  std::deque<automata::StateId> queue;
  for (automata::StateId t : targets) d[t] = 0, queue.push_back(t);
  while (!queue.empty()) {
    automata::StateId s = queue.front();
    queue.pop_front();
    for (automata::StateId p : rev[s])
      if (d[p] == kUnreachable) d[p] = d[s] + 1, queue.push_back(p);
  }
  return d;
}

std::vector<int> NbaView::distances_to(automata::StateId target) const {
  std::vector<int> d = bfs({target}, true), dp = bfs({target}, false);
  for (automata::StateId q = 0; q < num_states(); ++q)
    if (d[q] == kUnreachable) d[q] = dp[q];
  return d;
}
std::vector<automata::StateId> NbaView::advance(automata::StateId q,
                                                const std::vector<automata::Letter>& letters) const {
  std::vector<automata::StateId> cur{q}, next;
  for (automata::Letter l : letters) {
    next.clear();
    for (automata::StateId s : cur)
      for (const Edge& e : edges_[s])
        if (e.guard.holds(l)) next.push_back(e.dst);
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    cur.swap(next);
    if (cur.empty()) break;
  }
  return cur;
}

}  // namespace vrpc::planner
