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
  Point x0 = lasso.prefix[0].x;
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

  // Walk the prefix letters then one cycle's, from the initial state; cut
  // where the state changes, merging changes read at the same place. A
  // subgoal is in the prefix when the letter that fires it is.
  std::vector<WordLetter> letters = run.prefix_letters;
  letters.insert(letters.end(), run.cycle_letters.begin(), run.cycle_letters.end());
  std::vector<StateId> states = run.prefix_states;
  states.insert(states.end(), run.cycle_states.begin(), run.cycle_states.end());
  const std::size_t prefix_len = run.prefix_letters.size();

  Subgoal cur;
  auto begin = [&](StateId from, Point at) {
    cur = Subgoal{};
    cur.from = cur.to = from;
    cur.start = at;
    cur.path = {at};
    self_loop_avoid(from, cur);
  };
  begin(nba.initial(), lasso.prefix[0].x);
  StateId prev = nba.initial();
  bool open_change = false;  // cur has fired and may still merge
  std::size_t suffix_changes = 0;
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
      if (!open_change) {
        cur.locate = w.at;
        cur.label = w.label;
        cur.phase = j < prefix_len ? Phase::kPrefix : Phase::kSuffix;
        if (j >= prefix_len) ++suffix_changes;
      }
      cur.edges.emplace_back(prev, s);
      cur.to = s;
      if (const NbaView::Edge* e = edge(nba, prev, s))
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
  // A step that needs no proposition true (only negations: "leave the
  // nurse") has nothing to go to: fold it into the step after it.
  for (std::size_t i = 0; i + 1 < out.size();) {
    if (out[i].need.pos != 0 || out[i + 1].phase != out[i].phase) {
      ++i;
      continue;
    }
    Subgoal& next = out[i + 1];
    next.edges.insert(next.edges.begin(), out[i].edges.begin(), out[i].edges.end());
    next.need.neg |= out[i].need.neg & ~next.need.pos;
    next.from = out[i].from;
    next.from_has_self_loop = out[i].from_has_self_loop;
    std::vector<Point> path = out[i].path;
    for (Point p : next.path)
      if (distance(path.back(), p) > 1e-9) path.push_back(p);
    next.path = std::move(path);
    next.start = out[i].start;
    out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
  }
  // What the step goes to is not something to avoid on the way.
  for (Subgoal& g : out) g.avoid &= ~g.need.pos;
  if (suffix_changes == 0) {  // the cycle never changes state: hold it
    StateId q = run.prefix_states.back();
    Subgoal hold;
    hold.phase = Phase::kSuffix;
    hold.from = hold.to = q;
    hold.start = out.empty() ? lasso.prefix[0].x : out.back().locate;
    hold.locate = lasso.suffix[0].x;
    hold.path = {hold.start};
    for (const LassoStep& st : lasso.suffix)
      if (distance(hold.path.back(), st.x) > 1e-9) hold.path.push_back(st.x);
    hold.label = ws.label(hold.locate);
    self_loop_avoid(q, hold);
    out.push_back(hold);
  }
  return out;
}

}  // namespace vrpc::planner
