// The LTL -> Büchi pipeline, modelled on Spot's `ltl2tgba -B`:
// simplify (ltl/simplify.h), symbolic tableau to a TGBA (ltl_to_tgba.h),
// SCC filtering and direct simulation on the TGBA, SCC-aware
// degeneralization (degeneralize.h; several acceptance orders, global and
// per SCC, keeping the smallest result), then SCC filtering, direct and
// reverse simulation (simulation.h) on the state-based automaton; for
// syntactic obligations,
// the minimal weak deterministic automaton (wdba.h) when it is smaller.
#include "compiler/automata/translate.h"

#include <algorithm>
#include <cstdint>
#include <optional>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/degeneralize.h"
#include "compiler/automata/letter_set.h"
#include "compiler/automata/ltl_to_tgba.h"
#include "compiler/automata/simulation.h"
#include "compiler/automata/tgba.h"
#include "compiler/automata/wdba.h"
#include "compiler/ltl/simplify.h"

namespace vrpc::automata {

namespace {

/// After scc_filter on a state-based automaton: a state with one marked
/// edge gets all its edges marked again (the unmarked ones leave its SCC, so
/// the language does not change), so the automaton stays state-based.
void restore_state_based(Tgba& t) {
  for (auto& edges : t.out) {
    bool acc = false;
    for (const TgbaEdge& e : edges) acc = acc || e.acc != 0;
    if (acc)
      for (TgbaEdge& e : edges) e.acc = 1;
  }
}

/// Whether the edges of each state that stay in its SCC all have the same
/// marks.
bool marks_agree_in_sccs(const Tgba& t) {
  SccInfo info = compute_sccs(t);
  for (StateId s = 0; s < t.num_states(); ++s) {
    bool seen = false;
    Marks m = 0;
    for (const TgbaEdge& e : t.out[s]) {
      if (info.scc_of[s] != info.scc_of[e.dst]) continue;
      if (seen && e.acc != m) return false;
      seen = true;
      m = e.acc;
    }
  }
  return true;
}

/// Merges, in place, edges that differ only by their marks where one set of
/// marks contains the other (after restore_state_based all marks of a state
/// agree).
void remerge(Tgba& t) {
  bool duplicates = false;
  for (const auto& edges : t.out)
    for (std::size_t i = 0; i < edges.size() && !duplicates; ++i)
      for (std::size_t j = i + 1; j < edges.size() && !duplicates; ++j)
        duplicates = edges[i].dst == edges[j].dst && edges[i].acc == edges[j].acc;
  if (!duplicates) return;  // add_edge would rebuild the same edges in the same order
  Tgba r;
  r.aps = std::move(t.aps);
  r.num_sets = t.num_sets;
  r.initial = t.initial;
  r.names = std::move(t.names);
  r.out.resize(t.num_states());
  for (StateId s = 0; s < t.num_states(); ++s) {
    r.out[s].reserve(t.out[s].size());
    for (const TgbaEdge& e : t.out[s]) r.add_edge(s, e.dst, e.guard, e.acc);
  }
  t = std::move(r);
}

/// SCC filtering and direct simulation, to a fixpoint (at most 3 rounds);
/// with `reverse`, reverse simulation too. With `reduced`, `b` is already
/// the result of reduce_ba without reverse, so the first round starts with
/// the reverse simulation.
Nba reduce_ba(const Nba& b, bool reverse = false, bool reduced = false) {
  Tgba t = tgba_of_nba(b);
  for (int round = 0; round < 3; ++round) {
    std::size_t before = t.num_states();
    if (round > 0 || !reduced) {
      t = scc_filter(std::move(t));
      restore_state_based(t);
      remerge(t);
      t = direct_simulation(std::move(t));
    }
    if (reverse) {
      // As a TGBA first: the quotient is usable when, after SCC filtering,
      // the edges of each state inside its SCC agree on their marks (the
      // others are taken finitely often, their marks do not matter); else
      // accepting and non-accepting states are kept apart.
      // When no two states are equivalent, none are with the state-based
      // labels either (they only restrict the relation).
      Tgba merged = reverse_simulation(t);
      if (merged.num_states() < t.num_states()) {
        Tgba r = scc_filter(std::move(merged));
        if (r.num_states() < t.num_states() && marks_agree_in_sccs(r)) {
          restore_state_based(r);
          remerge(r);
          t = std::move(r);
        } else {
          t = reverse_simulation(t, true);
        }
      }
    }
    if (t.num_states() == before) break;
  }
  t = scc_filter(std::move(t));
  restore_state_based(t);
  remerge(t);
  return nba_of_state_based_tgba(t);
}

Nba translate_impl(ltl::Formula f, const TranslateOptions& opts, bool try_wdba,
                   bool check_children);

/// The number of accepting SCCs of `t` (with a cycle and every mark).
int accepting_sccs(const Tgba& t) {
  const SccInfo info = compute_sccs(t);
  int n = 0;
  for (int c = 0; c < info.count; ++c)
    n += info.has_cycle[c] && (info.marks[c] & t.all_sets()) == t.all_sets();
  return n;
}

/// Largest state-based automaton that gets reverse simulation (its cost
/// grows fast with the number of classes).
constexpr std::size_t kReverseMax = 100;

/// Whether `a` and `b` have the same states, acceptance and edges (names
/// aside).
bool same_structure(const Nba& a, const Nba& b) {
  if (a.num_states() != b.num_states() || a.initial != b.initial || a.accepting != b.accepting)
    return false;
  for (StateId s = 0; s < a.num_states(); ++s) {
    if (a.out[s].size() != b.out[s].size()) return false;
    for (std::size_t i = 0; i < a.out[s].size(); ++i)
      if (a.out[s][i].dst != b.out[s][i].dst || a.out[s][i].guard != b.out[s][i].guard)
        return false;
  }
  return true;
}

/// Whether no state of `a` has two edges sharing a letter.
bool is_deterministic(const Nba& a) {
  for (const auto& edges : a.out)
    for (std::size_t i = 0; i < edges.size(); ++i)
      for (std::size_t j = i + 1; j < edges.size(); ++j)
        if ((edges[i].guard & edges[j].guard) != bddfalse) return false;
  return true;
}

/// Whether a word of the deterministic weak automaton `w` is shown not to be
/// accepted by `b`: the words u·σ^ω where u leads `w` to one of its first 16
/// states (one letter of each guard on a breadth-first path) and σ is any
/// letter, for automata over at most 5 propositions with `b` of at most 32
/// states. A cheap refutation of L(w) ⊆ L(b) before the exact check, which
/// needs the automaton of the negation; false says nothing. Letters are bits
/// of a LetterSpace over the guards' support, sets of states of `b` bits of
/// a 32-bit word.
bool refutes_inclusion(const Nba& w, const Nba& b) {
  const std::size_t nb = b.num_states(), nw = w.num_states();
  if (b.aps.size() > 5 || nb > 32 || w.aps != b.aps) return false;
  std::vector<bdd> guards;
  for (const Nba* a : {&b, &w})
    for (const auto& edges : a->out)
      for (const NbaEdge& e : edges) guards.push_back(e.guard);
  std::optional<LetterSpace> space = LetterSpace::of(guards);
  if (!space || space->num_letters() > 32) return false;
  const unsigned num_letters = space->num_letters();
  // The letters of each edge, in the order of `guards`.
  std::vector<std::uint32_t> mask;
  mask.reserve(guards.size());
  for (const bdd& g : guards) mask.push_back(static_cast<std::uint32_t>(space->letters(g)[0]));
  // Where the letters of each state's edges start in `mask` (b's, then w's).
  std::vector<std::size_t> bfirst(nb), wfirst(nw);
  std::size_t next_edge = 0;
  for (StateId s = 0; s < nb; ++s) bfirst[s] = next_edge, next_edge += b.out[s].size();
  for (StateId q = 0; q < nw; ++q) wfirst[q] = next_edge, next_edge += w.out[q].size();
  using States = std::uint32_t;  // a set of states of b
  // good[σ]: the states of b from which it accepts σ^ω (a σ-path to an
  // accepting state on a σ-cycle).
  std::vector<States> good(num_letters, 0), reach(nb);
  for (unsigned sg = 0; sg < num_letters; ++sg) {
    // reach[s]: the states reached from s by one or more σ-steps.
    for (StateId s = 0; s < nb; ++s) {
      reach[s] = 0;
      for (std::size_t j = 0; j < b.out[s].size(); ++j)
        if (mask[bfirst[s] + j] >> sg & 1) reach[s] |= States{1} << b.out[s][j].dst;
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (StateId s = 0; s < nb; ++s) {
        States r = reach[s];
        for (States rest = r; rest != 0; rest &= rest - 1) r |= reach[__builtin_ctz(rest)];
        if (r != reach[s]) reach[s] = r, changed = true;
      }
    }
    States looping = 0;
    for (StateId s = 0; s < nb; ++s)
      if (b.accepting[s] && (reach[s] >> s & 1)) looping |= States{1} << s;
    for (StateId s = 0; s < nb; ++s)
      if ((looping >> s & 1) || (reach[s] & looping) != 0) good[sg] |= States{1} << s;
  }
  // Breadth-first over w; reached[q] = states of b after the path to q.
  std::vector<StateId> order{w.initial};
  std::vector<bool> seen(nw, false);
  std::vector<States> reached(nw, 0);
  std::vector<int> visit(nw);
  seen[w.initial] = true;
  reached[w.initial] = States{1} << b.initial;
  for (std::size_t i = 0; i < order.size() && i < 16; ++i) {
    const StateId q = order[i];
    for (unsigned sg = 0; sg < num_letters; ++sg) {
      // Run w on σ^ω from q (deterministic: at most one edge per letter).
      std::fill(visit.begin(), visit.end(), -1);
      StateId x = q;
      bool dead = false;
      for (int step = 0; visit[x] < 0; ++step) {
        visit[x] = step;
        std::size_t j = 0;
        while (j < w.out[x].size() && !(mask[wfirst[x] + j] >> sg & 1)) ++j;
        if (j == w.out[x].size()) {
          dead = true;
          break;
        }
        x = w.out[x][j].dst;
      }
      if (dead || !w.accepting[x]) continue;  // w is weak: the loop's states agree
      if ((reached[q] & good[sg]) == 0) return true;
    }
    for (std::size_t j = 0; j < w.out[q].size(); ++j) {
      const StateId d = w.out[q][j].dst;
      if (seen[d]) continue;
      seen[d] = true;
      const std::uint32_t l = mask[wfirst[q] + j];
      if (l == 0) continue;
      const unsigned sg = static_cast<unsigned>(__builtin_ctz(l));  // one letter of the guard
      States r = 0;
      for (States from = reached[q]; from != 0; from &= from - 1) {
        const auto s = static_cast<StateId>(__builtin_ctz(from));
        for (std::size_t k = 0; k < b.out[s].size(); ++k)
          if (mask[bfirst[s] + k] >> sg & 1) r |= States{1} << b.out[s][k].dst;
      }
      reached[d] = r;
      order.push_back(d);
    }
  }
  return false;
}

/// Replaces `b` by the minimal WDBA of its language when that is smaller and
/// exact: always for syntactic obligations, otherwise when the two language
/// inclusions hold (checked against the automaton of !f, as Spot's
/// `minimize_obligation` does, after a cheap search for a counterexample).
/// Returns true when it found the WDBA inexact, which shows that the
/// language is not an obligation (the construction of Dax, Eisinger and
/// Klaedtke is exact on every obligation): then no other automaton of the
/// same language needs the attempt.
bool try_minimize_obligation(ltl::Formula f, ltl::Formula g, Nba& b, const TranslateOptions& opts) {
  // A small deterministic automaton is left as it is: the simulations have
  // already merged what Moore minimization would (on the bench suites the
  // WDBA of a deterministic automaton was smaller once, at 66 states).
  if (b.num_states() <= 48 && is_deterministic(b)) return false;
  // A minimal weak DBA has no two states simulating each other and no two
  // edges on a letter, so the simulations do not shrink it: it must already
  // be smaller than b.
  auto w = minimize_wdba(b, 4 * b.num_states() + 16, {b.num_states(), b.num_edges()});
  if (!w) return false;
  const bool syntactic = f.is_syntactic_obligation() || g.is_syntactic_obligation();
  // The cheap refutation first: it needs no reduced WDBA.
  if (!syntactic && refutes_inclusion(*w, b)) return true;
  Nba wr = reduce_ba(*w);
  if (wr.num_states() > b.num_states() ||
      (wr.num_states() == b.num_states() && wr.num_edges() >= b.num_edges()))
    return false;
  if (!syntactic) {
    Nba neg = translate_impl(ltl::Formula::Not(f), opts, false, false);
    if (!intersection_empty(*w, neg) || !intersection_empty(b, complement_weak_dba(*w)))
      return true;
  }
  b = std::move(wr);
  return false;
}

/// Whether `a` accepts every word (one accepting state looping on true).
bool is_universal_nba(const Nba& a) {
  return a.num_states() == 1 && a.accepting[0] && a.out[0].size() == 1 &&
         a.out[0][0].guard == bddtrue;
}

/// Replaces the temporal children of a top-level `&` / `|` whose automaton
/// shows them valid or unsatisfiable by `1` / `0` (a cheap stand-in for
/// Spot's language-containment simplifications: the WDBA of an obligation
/// child is canonical, so a valid obligation is always caught).
ltl::Formula drop_trivial_children(ltl::Formula g, const TranslateOptions& opts) {
  if ((g.kind() != ltl::Op::kAnd && g.kind() != ltl::Op::kOr) || g.size() > 8) return g;
  bool changed = false;
  std::vector<ltl::Formula> kids;
  for (ltl::Formula k : g.kids()) {
    if (!k.is_boolean() && k.is_syntactic_obligation() && !k.is_syntactic_safety() &&
        !k.is_syntactic_guarantee() && k.length() <= 40) {
      Nba a = translate_impl(k, opts, true, false);
      if (a.num_edges() == 0) {
        k = ltl::Formula::ff();
        changed = true;
      } else if (is_universal_nba(a)) {
        k = ltl::Formula::tt();
        changed = true;
      }
    }
    kids.push_back(k);
  }
  if (!changed) return g;
  ltl::Formula r = g.kind() == ltl::Op::kAnd ? ltl::Formula::And(kids) : ltl::Formula::Or(kids);
  return ltl::simplify(r);
}

/// The pipeline after simplification: `g` is the NNF formula to translate,
/// `f` the original one (for the obligation checks); `reverse` enables
/// reverse simulation (skipped for the inner translations, whose automata
/// only serve language checks).
Nba translate_simplified(ltl::Formula f, ltl::Formula g, const TranslateOptions& opts,
                         bool try_wdba, bool reverse, std::size_t* tgba_states = nullptr,
                         bool* not_obligation = nullptr);

/// Whether `f` has a subformula `F(a & s)` with `s` both eventual and
/// universal (like `G F b`): the other direction of the suspension rewrites
/// makes it `F a & s` (the first one merges `F a & s` into it). On the
/// bench suites, only such conjunctions ever gave a smaller automaton in
/// the other direction; disjunctions under F (`F(G a | G F b)`) never did.
bool has_suspendable_conjunct_under_f(ltl::Formula f) {
  if (f.kind() == ltl::Op::kF && f[0].kind() == ltl::Op::kAnd)
    for (std::size_t i = 0; i < f[0].size(); ++i)
      if (f[0][i].is_eventual() && f[0][i].is_universal()) return true;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (has_suspendable_conjunct_under_f(f[i])) return true;
  return false;
}

Nba translate_impl(ltl::Formula f, const TranslateOptions& opts, bool try_wdba,
                   bool check_children) {
  ensure_bdd_init();
  if (!opts.simplify) return translate_simplified(f, ltl::nnf(f), opts, try_wdba, check_children);
  ltl::Formula g = ltl::simplify(f);
  if (opts.reduce && check_children) g = drop_trivial_children(g, opts);
  std::size_t tgba_states = 0;
  bool not_obligation = false;
  Nba b = translate_simplified(f, g, opts, try_wdba, check_children, &tgba_states,
                               &not_obligation);
  if (opts.reduce && check_children && b.num_states() > 2 && b.num_states() <= 32 &&
      b.num_states() > tgba_states && has_suspendable_conjunct_under_f(g)) {
    // The other direction of the suspension rewrites sometimes wins (on
    // the bench suites, not on automata above 32 states since reverse
    // simulation, where it costs most, nor on automata no bigger than
    // their reduced TGBA, like G F a & G F b: the same heuristic as for
    // the acceptance orders below, saving a second translation).
    ltl::Formula g2 = ltl::simplify(f, {.merge_under_f = false});
    if (g2 != g) {
      Nba b2 = translate_simplified(f, g2, opts, try_wdba && !not_obligation, true);
      if (b2.num_states() < b.num_states() ||
          (b2.num_states() == b.num_states() && b2.num_edges() < b.num_edges()))
        b = std::move(b2);
    }
  }
  return b;
}

Nba translate_simplified(ltl::Formula f, ltl::Formula g, const TranslateOptions& opts,
                         bool try_wdba, bool reverse, std::size_t* tgba_states,
                         bool* not_obligation) {
  std::vector<ltl::Formula> state_formulas;
  Tgba t = ltl_to_tgba(g, opts.simplify, state_formulas);
  if (opts.reduce) {
    t = scc_filter(std::move(t));
    if (t.num_states() > 1) t = scc_filter(direct_simulation(std::move(t)));
  } else {
    t = scc_filter(std::move(t));  // degeneralize needs marks confined to accepting SCCs
  }
  if (tgba_states) *tgba_states = t.num_states();
  Nba b;
  if (!opts.reduce) {
    b = degeneralize(t);
  } else {
    // The order in which levels wait for the acceptance sets matters: try
    // every order for up to 3 sets, else the given and the reversed one.
    std::vector<unsigned> order;
    for (unsigned i = 0; i < t.num_sets; ++i) order.push_back(i);
    std::vector<std::vector<unsigned>> orders;
    bool every_order = false;  // every permutation of the sets is tried
    if (t.num_states() > 64 || t.num_states() == 1) {
      orders.push_back(order);
    } else if (t.num_sets <= 3 || (t.num_sets == 4 && t.num_states() <= 24)) {
      do orders.push_back(order);
      while (std::next_permutation(order.begin(), order.end()));
      every_order = true;
    } else {
      orders.push_back(order);
      std::reverse(order.begin(), order.end());
      orders.push_back(order);
    }
    bool first = true;
    // Direct simulation per order; reverse simulation (the costlier one)
    // once, on the automaton kept.
    std::vector<Nba> tried;  // degeneralizations already reduced
    // A degeneralization equal to an earlier one gives the same reduced
    // automaton, which cannot be strictly smaller.
    auto tried_before = [&](const Nba& d) {
      return std::any_of(tried.begin(), tried.end(),
                         [&](const Nba& x) { return same_structure(x, d); });
    };
    // Reduces d and keeps it when smaller than b (states, then edges).
    auto keep_if_smaller = [&](const Nba& d) {
      Nba c = reduce_ba(d, false);
      if (first || c.num_states() < b.num_states() ||
          (c.num_states() == b.num_states() && c.num_edges() < b.num_edges()))
        b = std::move(c);
      first = false;
    };
    for (const auto& o : orders) {
      Nba d = degeneralize(t, o);
      if (tried_before(d)) continue;
      keep_if_smaller(d);
      tried.push_back(std::move(d));
      if (b.num_states() <= t.num_states()) break;  // as small as the TGBA: good enough
    }
    // Each accepting SCC with its own order (the global orders above tie
    // the SCCs together, and above 3 sets try only two orders). With every
    // order tried and one accepting SCC, its result is one of theirs (the
    // order of the other SCCs' edges does not matter).
    if (b.num_states() > t.num_states() && t.num_states() > 1 && t.num_states() <= 64 &&
        !(every_order && accepting_sccs(t) <= 1))
      if (std::optional<Nba> d = degeneralize_per_scc(t); d && !tried_before(*d))
        keep_if_smaller(*d);
    if (reverse && b.num_states() > 1 && b.num_states() <= kReverseMax)
      b = reduce_ba(b, true, true);
    // Large automata here are products of independent obligations (like
    // F a & F b & ...), already deterministic: the subset construction
    // would only cost time.
    if (try_wdba && b.num_states() > 2 && b.num_states() <= 128 &&
        try_minimize_obligation(f, g, b, opts) && not_obligation)
      *not_obligation = true;
  }
  b.aps = ltl::atomic_propositions(f);
  resolve_deferred_names(b.names, state_formulas);
  return b;
}

}  // namespace

Nba translate(ltl::Formula f, const TranslateOptions& opts) {
  return translate_impl(f, opts, true, true);
}

}  // namespace vrpc::automata
