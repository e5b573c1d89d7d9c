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

  // The propositions the self-loop of q forbids: every cube negates them.
  auto forbidden = [&](StateId q) -> Letter {
    const NbaView::Edge* loop = edge(nba, q, q);
    if (!loop || loop->guard.cubes.empty()) return 0;
    Letter forbid = ~Letter{0};
    for (const automata::Cube& c : loop->guard.cubes) forbid &= c.neg;
    return forbid;
  };
  // The cube of edge a->b that letter l satisfies: fewest positive
  // literals (fewest things to go to), then fewest literals, then first.
  auto cube_of = [&](StateId a, StateId b, Letter l) {
    automata::Cube best;
    bool found = false;
    if (const NbaView::Edge* e = edge(nba, a, b))
      for (const automata::Cube& c : e->guard.cubes) {
        if (!c.holds(l)) continue;
        auto key = [](const automata::Cube& x) {
          return std::pair{__builtin_popcountll(x.pos), __builtin_popcountll(x.pos | x.neg)};
        };
        if (!found || key(c) < key(best)) best = c, found = true;
      }
    if (!found) throw std::logic_error("decompose: a letter takes an edge no cube of which holds");
    return best;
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
    cur.from = cur.to = cur.waits_in = from;
    cur.start = at;
    cur.path = {at};
    cur.from_has_self_loop = edge(nba, from, from) != nullptr;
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
        cur.phase = j < prefix_len ? Phase::kPrefix : Phase::kSuffix;
        if (j >= prefix_len) ++suffix_changes;
      }
      cur.fired.push_back({prev, s, cube_of(prev, s, w.label), w.label, j, w.at});
      cur.to = s;
      open_change = true;
    }
    prev = s;
  }
  if (open_change) out.push_back(cur);
  // A step that needs no proposition true (only negations: "leave the
  // nurse") has nothing to go to: fold it into the step after it. Its edges
  // fire on the way, where their letters are read; the next step's firing
  // at its `locate` stays what its guard describes.
  auto negations_only = [](const Subgoal& g) {
    return std::all_of(g.fired.begin(), g.fired.end(),
                       [](const FiredEdge& e) { return e.cube.pos == 0; });
  };
  for (std::size_t i = 0; i + 1 < out.size();) {
    if (!negations_only(out[i]) || out[i + 1].phase != out[i].phase) {
      ++i;
      continue;
    }
    Subgoal& next = out[i + 1];
    next.fired.insert(next.fired.begin(), out[i].fired.begin(), out[i].fired.end());
    next.fire += out[i].fired.size();
    next.from = out[i].from;
    next.from_has_self_loop = out[i].from_has_self_loop;
    std::vector<Point> path = out[i].path;
    for (Point p : next.path)
      if (distance(path.back(), p) > 1e-9) path.push_back(p);
    next.path = std::move(path);
    next.start = out[i].start;
    out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
  }
  for (Subgoal& g : out) {
    const FiredEdge& f = g.fired[g.fire];
    g.guard = f.cube;
    g.label = f.label;
    g.waits_in = f.from;
    for (std::size_t k = g.fire; k < g.fired.size(); ++k) g.targets |= g.fired[k].cube.pos;
    // What the step goes to is not something to avoid on the way.
    g.avoid = forbidden(g.waits_in) & ~g.targets;
  }
  if (suffix_changes == 0) {  // the cycle never changes state: hold it
    StateId q = run.prefix_states.back();
    Subgoal hold;
    hold.phase = Phase::kSuffix;
    hold.from = hold.to = hold.waits_in = q;
    hold.start = out.empty() ? lasso.prefix[0].x : out.back().locate;
    hold.locate = lasso.suffix[0].x;
    hold.path = {hold.start};
    for (const LassoStep& st : lasso.suffix)
      if (distance(hold.path.back(), st.x) > 1e-9) hold.path.push_back(st.x);
    hold.label = ws.label(hold.locate);
    hold.from_has_self_loop = edge(nba, q, q) != nullptr;
    hold.avoid = forbidden(q);
    out.push_back(hold);
  }
  return out;
}

}  // namespace vrpc::planner
