#include "compiler/planner/decompose.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace vrpc::planner {

using automata::Letter;
using automata::StateId;

namespace {

/// States s_1..s_k with s_0 = from, s_j in δ(s_j-1, σ_j), s_k = to; the
/// lexicographically smallest such sequence.
std::vector<StateId> run_between(const NbaView& nba, StateId from, StateId to,
                                 const std::vector<WordLetter>& word) {
  const std::size_t k = word.size();
  // reach[j] = states reachable after j letters that can still end in `to`.
  std::vector<std::vector<bool>> fwd(k + 1, std::vector<bool>(nba.num_states()));
  fwd[0][from] = true;
  for (std::size_t j = 0; j < k; ++j)
    for (StateId s = 0; s < nba.num_states(); ++s)
      if (fwd[j][s])
        for (const NbaView::Edge& e : nba.out(s))
          if (e.guard.holds(word[j].label)) fwd[j + 1][e.dst] = true;
  if (!fwd[k][to]) throw std::logic_error("the lasso's word does not drive the NBA as planned");
  std::vector<std::vector<bool>> ok(k + 1, std::vector<bool>(nba.num_states()));
  ok[k][to] = true;
  for (std::size_t j = k; j-- > 0;)
    for (StateId s = 0; s < nba.num_states(); ++s)
      if (fwd[j][s])
        for (const NbaView::Edge& e : nba.out(s))
          if (ok[j + 1][e.dst] && e.guard.holds(word[j].label)) ok[j][s] = true;
  std::vector<StateId> out;
  StateId cur = from;
  for (std::size_t j = 0; j < k; ++j) {
    StateId next = 0;
    bool found = false;
    for (const NbaView::Edge& e : nba.out(cur))
      if (ok[j + 1][e.dst] && e.guard.holds(word[j].label) && (!found || e.dst < next))
        next = e.dst, found = true;
    out.push_back(next);
    cur = next;
  }
  return out;
}

const NbaView::Edge* edge(const NbaView& nba, StateId a, StateId b) {
  for (const NbaView::Edge& e : nba.out(a))
    if (e.dst == b) return &e;
  return nullptr;
}

}  // namespace

LassoRun replay(const Lasso& lasso, const NbaView& nba, const Workspace& ws) {
  if (lasso.prefix.empty() || lasso.suffix.empty())
    throw std::logic_error("replay: empty lasso");
  LassoRun r;
  auto append = [&](std::vector<WordLetter>& letters, std::vector<StateId>& states,
                    StateId from, StateId to, const std::vector<WordLetter>& word) {
    for (StateId s : run_between(nba, from, to, word)) states.push_back(s);
    letters.insert(letters.end(), word.begin(), word.end());
  };
  Point2 x0 = lasso.prefix[0].x;
  append(r.prefix_letters, r.prefix_states, nba.initial(), lasso.prefix[0].q,
         {WordLetter{ws.label(x0), x0}});
  for (std::size_t i = 0; i + 1 < lasso.prefix.size(); ++i)
    append(r.prefix_letters, r.prefix_states, lasso.prefix[i].q, lasso.prefix[i + 1].q,
           segment_word(ws, lasso.prefix[i].x, lasso.prefix[i + 1].x));
  const std::size_t n = lasso.suffix.size();
  for (std::size_t i = 0; i < n; ++i) {
    const LassoStep& a = lasso.suffix[i];
    const LassoStep& b = lasso.suffix[(i + 1) % n];
    append(r.cycle_letters, r.cycle_states, a.q, b.q, segment_word(ws, a.x, b.x));
  }
  return r;
}

std::vector<Subgoal> decompose(const Lasso& lasso, const NbaView& nba, const Workspace& ws) {
  LassoRun run = replay(lasso, nba, ws);
  std::vector<Subgoal> out;

  auto self_loop_avoid = [&](StateId q, Subgoal& g) {
    const NbaView::Edge* loop = edge(nba, q, q);
    g.from_has_self_loop = loop != nullptr;
    if (!loop) return;
    Letter forbid = ~Letter{0};
    for (const automata::Cube& c : loop->guard.cubes) forbid &= c.neg;
    g.avoid = loop->guard.cubes.empty() ? 0 : forbid;
  };

  // Walks letters with their states from state `q`, position `pos`; cuts
  // where the state changes; merges changes at the same place.
  auto cut = [&](Phase phase, StateId q, Point2 pos, const std::vector<WordLetter>& letters,
                 const std::vector<StateId>& states) {
    Subgoal cur;
    auto begin = [&](StateId from, Point2 at) {
      cur = Subgoal{};
      cur.phase = phase;
      cur.from = from;
      cur.to = from;
      cur.start = at;
      cur.path = {at};
      self_loop_avoid(from, cur);
    };
    begin(q, pos);
    StateId prev = q;
    bool open_change = false;  // cur has fired and may still merge
    for (std::size_t j = 0; j < letters.size(); ++j) {
      const WordLetter& w = letters[j];
      StateId s = states[j];
      if (open_change && (s == prev || distance(w.at, cur.locate) > 1e-9)) {
        out.push_back(cur);
        begin(prev, cur.locate);
        open_change = false;
      }
      if (distance(cur.path.back(), w.at) > 1e-9) cur.path.push_back(w.at);
      if (s != prev) {
        const NbaView::Edge* e = edge(nba, prev, s);
        if (!open_change) {
          cur.locate = w.at;
          cur.label = w.label;
        }
        cur.edges.emplace_back(prev, s);
        cur.to = s;
        if (e)
          for (const automata::Cube& c : e->guard.cubes)
            if (c.holds(w.label)) {
              cur.need.pos |= c.pos;
              cur.need.neg |= c.neg;
              break;
            }
        open_change = true;
      }
      prev = s;
    }
    if (open_change) out.push_back(cur);
    return prev;
  };

  StateId q = cut(Phase::kPrefix, nba.initial(), lasso.prefix[0].x, run.prefix_letters,
                  run.prefix_states);
  std::size_t before = out.size();
  cut(Phase::kSuffix, q, lasso.suffix[0].x, run.cycle_letters, run.cycle_states);
  if (out.size() == before) {  // the cycle never changes state: hold it
    Subgoal hold;
    hold.phase = Phase::kSuffix;
    hold.from = hold.to = q;
    hold.start = hold.locate = lasso.suffix[0].x;
    for (const LassoStep& s : lasso.suffix) hold.path.push_back(s.x);
    hold.label = ws.label(hold.start);
    self_loop_avoid(q, hold);
    out.push_back(hold);
  }
  return out;
}

}  // namespace vrpc::planner
