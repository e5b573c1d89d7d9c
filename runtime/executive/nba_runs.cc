#include "runtime/executive/nba_runs.h"

#include <algorithm>

namespace vrpc::executive {

NbaRuns::NbaRuns(const MissionModel& mission)
    : mission_(mission), visits_(static_cast<std::size_t>(mission.num_states()), -1) {
  visits_[static_cast<std::size_t>(mission.initial())] = 0;
}

bool NbaRuns::can_read(Letter l) const {
  for (State q = 0; q < mission_.num_states(); ++q) {
    if (visits_[static_cast<std::size_t>(q)] < 0) continue;
    for (const Edge& e : mission_.out(q))
      if (e.guard.holds(l)) return true;
  }
  return false;
}

bool NbaRuns::read(Letter l) {
  std::vector<int> next(visits_.size(), -1);
  bool any = false;
  for (State q = 0; q < mission_.num_states(); ++q) {
    int v = visits_[static_cast<std::size_t>(q)];
    if (v < 0) continue;
    for (const Edge& e : mission_.out(q)) {
      if (!e.guard.holds(l)) continue;
      int nv = v + (mission_.accepting(e.dst) ? 1 : 0);
      int& slot = next[static_cast<std::size_t>(e.dst)];
      slot = std::max(slot, nv);
      any = true;
    }
  }
  if (!any) return false;
  visits_ = std::move(next);
  ++letters_;
  return true;
}

std::vector<State> NbaRuns::states() const {
  std::vector<State> out;
  for (State q = 0; q < mission_.num_states(); ++q)
    if (visits_[static_cast<std::size_t>(q)] >= 0) out.push_back(q);
  return out;
}

std::optional<State> NbaRuns::accepting_hold(Letter l) const {
  std::optional<State> best;
  for (State q = 0; q < mission_.num_states(); ++q) {
    if (visits_[static_cast<std::size_t>(q)] < 0 || !mission_.accepting(q)) continue;
    const automata::CubeGuard* loop = mission_.guard(q, q);
    if (!loop || !loop->holds(l)) continue;
    if (!best || visits_[static_cast<std::size_t>(q)] > visits_[static_cast<std::size_t>(*best)]) best = q;
  }
  return best;
}

}  // namespace vrpc::executive
