// The LTL -> Büchi pipeline, modelled on Spot's `ltl2tgba -B`:
// simplify (ltl/simplify.h), symbolic tableau to a TGBA (ltl_to_tgba.h),
// SCC filtering and direct simulation on the TGBA, SCC-aware
// degeneralization (degeneralize.h), then SCC filtering, direct and
// reverse simulation (simulation.h) on the state-based automaton; for
// syntactic obligations,
// the minimal weak deterministic automaton (wdba.h) when it is smaller.
#include "compiler/automata/translate.h"

#include <algorithm>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/degeneralize.h"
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

/// Merges edges that differ only by their marks where one set of marks
/// contains the other (after restore_state_based all marks of a state agree).
Tgba remerge(const Tgba& t) {
  Tgba r;
  r.aps = t.aps;
  r.num_sets = t.num_sets;
  r.initial = t.initial;
  r.names = t.names;
  r.out.resize(t.num_states());
  for (StateId s = 0; s < t.num_states(); ++s)
    for (const TgbaEdge& e : t.out[s]) r.add_edge(s, e.dst, e.guard, e.acc);
  return r;
}

/// SCC filtering and direct simulation, to a fixpoint (at most 3 rounds);
/// with `reverse`, reverse simulation too.
Nba reduce_ba(const Nba& b, bool reverse = false) {
  Tgba t = tgba_of_nba(b);
  for (int round = 0; round < 3; ++round) {
    std::size_t before = t.num_states();
    t = scc_filter(t);
    restore_state_based(t);
    t = remerge(t);
    t = direct_simulation(t);
    if (reverse) {
      // As a TGBA first: the quotient is usable when, after SCC filtering,
      // the edges of each state inside its SCC agree on their marks (the
      // others are taken finitely often, their marks do not matter); else
      // accepting and non-accepting states are kept apart.
      Tgba r = scc_filter(reverse_simulation(t));
      if (r.num_states() < t.num_states() && marks_agree_in_sccs(r)) {
        restore_state_based(r);
        t = remerge(r);
      } else {
        t = reverse_simulation(t, true);
      }
    }
    if (t.num_states() == before) break;
  }
  t = scc_filter(t);
  restore_state_based(t);
  return nba_of_state_based_tgba(remerge(t));
}

Nba translate_impl(ltl::Formula f, const TranslateOptions& opts, bool try_wdba,
                   bool check_children);

/// Largest state-based automaton that gets reverse simulation (its cost
/// grows fast with the number of classes).
constexpr std::size_t kReverseMax = 100;

/// Replaces `b` by the minimal WDBA of its language when that is smaller and
/// exact: always for syntactic obligations, otherwise when the two language
/// inclusions hold (checked against the automaton of !f, as Spot's
/// `minimize_obligation` does).
void try_minimize_obligation(ltl::Formula f, ltl::Formula g, Nba& b, const TranslateOptions& opts) {
  auto w = minimize_wdba(b, 4 * b.num_states() + 16);
  if (!w) return;
  Nba wr = reduce_ba(*w);
  if (wr.num_states() > b.num_states() ||
      (wr.num_states() == b.num_states() && wr.num_edges() >= b.num_edges()))
    return;
  if (!f.is_syntactic_obligation() && !g.is_syntactic_obligation()) {
    Nba neg = translate_impl(ltl::Formula::Not(f), opts, false, false);
    if (!intersection_empty(*w, neg) || !intersection_empty(b, complement_weak_dba(*w))) return;
  }
  b = std::move(wr);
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
  for (ltl::Formula k : g.children()) {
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
                         bool try_wdba, bool reverse);

Nba translate_impl(ltl::Formula f, const TranslateOptions& opts, bool try_wdba,
                   bool check_children) {
  ensure_bdd_init();
  if (!opts.simplify) return translate_simplified(f, ltl::nnf(f), opts, try_wdba, check_children);
  ltl::Formula g = ltl::simplify(f);
  if (opts.reduce && check_children) g = drop_trivial_children(g, opts);
  Nba b = translate_simplified(f, g, opts, try_wdba, check_children);
  if (opts.reduce && check_children && b.num_states() > 2 && b.num_states() <= 32) {
    // The other direction of the suspension rewrites sometimes wins (on
    // the bench suites, not on automata above 32 states since reverse
    // simulation, where it costs most).
    ltl::Formula g2 = ltl::simplify(f, {.merge_under_f = false});
    if (g2 != g) {
      Nba b2 = translate_simplified(f, g2, opts, try_wdba, true);
      if (b2.num_states() < b.num_states() ||
          (b2.num_states() == b.num_states() && b2.num_edges() < b.num_edges()))
        b = std::move(b2);
    }
  }
  return b;
}

Nba translate_simplified(ltl::Formula f, ltl::Formula g, const TranslateOptions& opts,
                         bool try_wdba, bool reverse) {
  Tgba t = ltl_to_tgba(g, opts.simplify);
  if (opts.reduce) {
    t = scc_filter(t);
    if (t.num_states() > 1) t = scc_filter(direct_simulation(t));
  } else {
    t = scc_filter(t);  // degeneralize needs marks confined to accepting SCCs
  }
  Nba b;
  if (!opts.reduce) {
    b = degeneralize(t);
  } else {
    // The order in which levels wait for the acceptance sets matters: try
    // every order for up to 3 sets, else the given and the reversed one.
    std::vector<unsigned> order;
    for (unsigned i = 0; i < t.num_sets; ++i) order.push_back(i);
    std::vector<std::vector<unsigned>> orders;
    if (t.num_states() > 64 || t.num_states() == 1) {
      orders.push_back(order);
    } else if (t.num_sets <= 3 || (t.num_sets == 4 && t.num_states() <= 24)) {
      do orders.push_back(order);
      while (std::next_permutation(order.begin(), order.end()));
    } else {
      orders.push_back(order);
      std::reverse(order.begin(), order.end());
      orders.push_back(order);
    }
    bool first = true;
    // Direct simulation per order; reverse simulation (the costlier one)
    // once, on the automaton kept.
    for (const auto& o : orders) {
      Nba c = reduce_ba(degeneralize(t, o), false);
      if (first || c.num_states() < b.num_states() ||
          (c.num_states() == b.num_states() && c.num_edges() < b.num_edges()))
        b = std::move(c);
      first = false;
      if (b.num_states() <= t.num_states()) break;  // as small as the TGBA: good enough
    }
    if (reverse && b.num_states() > 1 && b.num_states() <= kReverseMax) b = reduce_ba(b, true);
    // Large automata here are products of independent obligations (like
    // F a & F b & ...), already deterministic: the subset construction
    // would only cost time.
    if (try_wdba && b.num_states() > 2 && b.num_states() <= 128)
      try_minimize_obligation(f, g, b, opts);
  }
  b.aps = ltl::atomic_propositions(f);
  return b;
}

}  // namespace

Nba translate(ltl::Formula f, const TranslateOptions& opts) {
  return translate_impl(f, opts, true, true);
}

}  // namespace vrpc::automata
