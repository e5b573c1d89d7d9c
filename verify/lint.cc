#include "verify/lint.h"

#include <set>

#include <algorithm>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/emptiness.h"
#include "compiler/automata/guard.h"
#include "compiler/automata/translate.h"
#include "compiler/automata/satisfiability.h"
#include "compiler/ltl/print.h"
#include "compiler/front/load.h"
#include "compiler/automata/map_language.h"
#include "compiler/world/map_letters.h"
#include "compiler/world/task_labeling.h"

namespace vrpc::verify {

Diagnostics lint_mission(const std::string& spec_path, const LintOptions& opts) {
  Diagnostics d;
  std::optional<front::LoadedMission> lm =
      front::load_mission(spec_path, opts.map_path, front::MapUse::kIfNamed, d);
  if (!lm) return d;
  const spec::Mission& m = lm->mission;
  const Span task_span = m.task_span;

  // Conflicting and implied conjuncts.
  std::vector<ltl::Formula> cs;
  for (const spec::Conjunct& c : m.conjuncts) cs.push_back(c.formula);
  automata::SatReport sat = automata::analyze_satisfiability(cs);
  if (!sat.example) {
    std::string which;
    for (std::size_t i : sat.core) which += (which.empty() ? "" : ", ") + std::to_string(i + 1);
    d.error(lm->spec, task_span,
            "the task is unsatisfiable: conjuncts " + which + " conflict" +
                (sat.core_is_minimum ? " (a smallest conflicting set)" : ""));
    for (std::size_t i : sat.core) {
      Diagnostic& n = d.error(lm->spec, m.conjuncts[i].span, "conflicting conjunct " + std::to_string(i + 1));
      n.severity = Severity::kNote;
    }
  }
  for (std::size_t k = 0; k < sat.implied.size(); ++k) {
    std::size_t i = sat.implied[k];
    d.warning(lm->spec, m.conjuncts[i].span, "implied-conjunct",
              "conjunct " + std::to_string(i + 1) + " '" + ltl::to_string(cs[i]) + "' " +
                  (sat.repeats[k] ? "repeats conjunct " + std::to_string(*sat.repeats[k] + 1)
                                  : std::string("is implied by the other conjuncts")));
  }
  if (!lm->world) return d;  // the geometric checks need the map
  const world::World& w = *lm->world;

  std::vector<ltl::Formula> props = ltl::atomic_propositions(m.task);
  const std::size_t np = props.size();
  // The task's propositions, then the regions of bindings the task does not
  // name itself (to see where each binding holds).
  std::vector<ltl::Formula> scan = props;
  for (ltl::Formula p : props)
    if (p.prop().is_bound_object())
      for (ltl::Formula r : ltl::atomic_propositions(p.prop().binding))
        if (std::find(scan.begin(), scan.end(), r) == scan.end()) scan.push_back(r);
  if (scan.size() > world::Labeling::kMaxProps) return d;
  world::TaskLabeling lab(w, scan);
  // The letters the robot can read on this map, from its start (one scan).
  const world::MapLetters ml = world::map_letters(lab, opts.grid);
  const world::Label mask = np >= 64 ? ~world::Label{0} : (world::Label{1} << np) - 1;
  std::vector<world::Label> letters;
  for (world::Label l : ml.letters) letters.push_back(l & mask);
  std::sort(letters.begin(), letters.end());
  letters.erase(std::unique(letters.begin(), letters.end()), letters.end());
  const world::Label start = ml.start & mask;
  std::vector<bool> holds_somewhere(np, false);
  for (std::size_t i = 0; i < np; ++i)
    for (world::Label l : ml.letters) holds_somewhere[i] = holds_somewhere[i] || ((l >> i) & 1);
  // Propositions planned by exploration: the runtime will search for them.
  for (std::size_t i = 0; i < np; ++i) {
    if (!lab.exploring(i) || !holds_somewhere[i]) continue;  // else the error below says it
    const ltl::Proposition& pr = props[i].prop();
    if (!pr.is_bound_object())
      d.warning(lm->spec, task_span, "search-everywhere",
                "'" + pr.name + "' has no known instance and no binding: the runtime must search the whole map");
    else
      d.warning(lm->spec, task_span, "no-qualifying-instance",
                "no prior instance of '" + pr.object_class + "' satisfies the binding of '" + pr.name +
                    "': it is planned by exploration (taken to hold wherever " +
                    ltl::binding_to_string(pr.binding) +
                    " holds) and the runtime will search for it there");
  }
  for (std::size_t i = 0; i < np; ++i) {
    const ltl::Proposition& pr = props[i].prop();
    bool binding_somewhere = false;
    for (world::Label l : ml.letters)
      if (pr.is_bound_object()) binding_somewhere = binding_somewhere || world::binding_holds(pr.binding, scan, l);
    if (pr.is_bound_object() && !binding_somewhere)
      d.error(lm->spec, task_span,
              "the binding of '" + pr.name + "' holds on no free position of the map reachable from the start: no " +
                  pr.object_class + " there could ever be reached");
    else if (!pr.is_bound_object() && w.map().find_region(pr.name) && !holds_somewhere[i])
      d.error(lm->spec, task_span,
              "region '" + pr.name + "' has no free position for the robot reachable from the start");
  }
  // The propositions some guard needs at once that never hold together.
  auto never_together = [&](const automata::Nba& nba) {
    std::set<std::string> out;
    for (const auto& es : nba.out)
      for (const automata::NbaEdge& e : es)
        for (const automata::Cube& c : automata::cube_guard(e.guard, props).cubes) {
          bool ok = false;
          for (world::Label l : letters) ok = ok || ((l & c.pos) == c.pos && (l & c.neg) == 0);
          if (ok || __builtin_popcountll(c.pos) < 2) continue;
          std::string names;
          for (std::size_t i = 0; i < props.size(); ++i)
            if ((c.pos >> i) & 1) names += (names.empty() ? "'" : " & '") + props[i].ap_name() + "'";
          out.insert(names);
        }
    std::string s;
    for (const std::string& n : out) s += (s.empty() ? "" : "; or ") + n;
    return s;
  };
  // An automaton restricted to the map's letters, read from the start's
  // letter, that accepts nothing cannot be satisfied on this map.
  bool conjunct_blocked = false;
  std::vector<std::size_t> refuse_start;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    automata::Nba nba = automata::translate(cs[i]);
    if (automata::is_empty(nba)) continue;
    automata::MapSatisfiability ms = automata::satisfiable_over(nba, props, letters, start);
    if (ms.verdict == automata::MapVerdict::kSatisfiable) continue;
    if (ms.verdict != automata::MapVerdict::kNoWord) {
      refuse_start.push_back(i);
      continue;
    }
    conjunct_blocked = true;
    std::string why = never_together(nba);
    d.error(lm->spec, m.conjuncts[i].span,
            "conjunct " + std::to_string(i + 1) + " cannot be satisfied on this map" +
                (why.empty() ? std::string(": the labels it needs never occur")
                             : ": it needs " + why + " at once, which never hold together here"));
  }
  if (!conjunct_blocked && sat.example) {
    automata::MapSatisfiability ms = automata::satisfiable_over(sat.nba, props, letters, start);
    if (ms.verdict == automata::MapVerdict::kNoWord) {
      std::string why = never_together(sat.nba);
      d.error(lm->spec, task_span,
              "the task cannot be satisfied on this map" +
                  (why.empty() ? std::string(": the labels it needs never occur together")
                               : ": every way to satisfy it needs " + why + " at once"));
    } else if (ms.verdict != automata::MapVerdict::kSatisfiable) {
      d.error(lm->spec, task_span,
              "the task cannot hold from the robot's start: " + automata::why_not(ms, props, start));
      for (std::size_t i : refuse_start) {
        Diagnostic& n = d.error(lm->spec, m.conjuncts[i].span,
                                "conjunct " + std::to_string(i + 1) + " alone cannot hold from the start");
        n.severity = Severity::kNote;
      }
    }
  }
  return d;
}

}  // namespace vrpc::verify
