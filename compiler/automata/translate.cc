// The LTL -> Büchi pipeline, modelled on Spot's `ltl2tgba -B`:
// simplify (ltl/simplify.h), symbolic tableau to a TGBA (ltl_to_tgba.h),
// SCC filtering and direct simulation on the TGBA, SCC-aware
// degeneralization (degeneralize.h), then SCC filtering and direct
// simulation again on the state-based automaton; for syntactic obligations,
// the minimal weak deterministic automaton (wdba.h) when it is smaller.
#include "compiler/automata/translate.h"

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

Nba reduce_ba(const Nba& b) {
  Tgba t = tgba_of_nba(b);
  for (int round = 0; round < 3; ++round) {
    std::size_t before = t.num_states();
    t = scc_filter(t);
    restore_state_based(t);
    t = remerge(t);
    t = direct_simulation(t);
    if (t.num_states() == before) break;
  }
  t = scc_filter(t);
  restore_state_based(t);
  return nba_of_state_based_tgba(remerge(t));
}

Nba translate_impl(ltl::Formula f, const TranslateOptions& opts, bool try_wdba);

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
    Nba neg = translate_impl(ltl::Formula::Not(f), opts, false);
    if (!intersection_empty(*w, neg) || !intersection_empty(b, complement_weak_dba(*w))) return;
  }
  b = std::move(wr);
}

Nba translate_impl(ltl::Formula f, const TranslateOptions& opts, bool try_wdba) {
  ensure_bdd_init();
  ltl::Formula g = opts.simplify ? ltl::simplify(f) : ltl::nnf(f);
  Tgba t = ltl_to_tgba(g, opts.simplify);
  if (opts.reduce) {
    t = scc_filter(t);
    if (t.num_states() > 1) t = scc_filter(direct_simulation(t));
  } else {
    t = scc_filter(t);  // degeneralize needs marks confined to accepting SCCs
  }
  Nba b = degeneralize(t);
  if (opts.reduce) {
    b = reduce_ba(b);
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
  return translate_impl(f, opts, true);
}

}  // namespace vrpc::automata
