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
#include "compiler/world/labeling.h"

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
  for (ltl::Formula p : props) {
    const ltl::Proposition& pr = p.prop();
    const bool object = pr.is_bound_object() || !w.map().find_region(pr.name);
    const std::string cls = pr.is_bound_object() ? pr.object_class : pr.name;
    if (object && !pr.is_bound_object() && w.instances(cls).empty())
      d.warning(lm->spec, task_span, "search-everywhere",
                "'" + cls + "' has no known instance and no binding: the runtime must search the whole map");
  }

  // One scan of free space: which labels occur, which bindings hold somewhere.
  world::Labeling lab(w, props);
  std::set<world::Label> seen;
  std::vector<bool> binding_free(props.size(), false);
  const world::Box2 b = w.map().bounds;
  for (double y = b.min.y + opts.grid / 2; y < b.max.y; y += opts.grid)
    for (double x = b.min.x + opts.grid / 2; x < b.max.x; x += opts.grid) {
      world::Point p{x, y};
      if (!w.is_free(p)) continue;
      seen.insert(lab.label_at(p));
      for (std::size_t i = 0; i < props.size(); ++i)
        if (props[i].prop().is_bound_object() && w.region_formula_holds(props[i].prop().binding, p))
          binding_free[i] = true;
    }
  for (std::size_t i = 0; i < props.size(); ++i) {
    const ltl::Proposition& pr = props[i].prop();
    if (pr.is_bound_object() && !binding_free[i])
      d.error(lm->spec, task_span,
              "the binding of '" + pr.name + "' holds on no free position of the map: no " +
                  pr.object_class + " there could ever be reached");
    else if (!pr.is_bound_object() && w.map().find_region(pr.name)) {
      bool any = false;
      for (world::Label l : seen) any = any || ((l >> i) & 1);
      if (!any) d.error(lm->spec, task_span, "region '" + pr.name + "' has no free position for the robot");
    }
  }
  // Letters the map can produce (at the scan's resolution): an automaton
  // restricted to them that becomes empty cannot be satisfied on this map.
  bdd possible = bddfalse;
  for (world::Label l : seen) {
    bdd cube = bddtrue;
    for (std::size_t i = 0; i < props.size(); ++i)
      cube &= ((l >> i) & 1) ? automata::bdd_of_ap(props[i]) : !automata::bdd_of_ap(props[i]);
    possible |= cube;
  }
  auto restricted_empty = [&](const automata::Nba& nba) {
    automata::Nba r = nba;
    r.aps = props;  // the restriction mentions every proposition of the task
    for (auto& es : r.out) {
      for (auto& e : es) e.guard &= possible;
      es.erase(std::remove_if(es.begin(), es.end(),
                              [](const automata::NbaEdge& e) { return e.guard == bddfalse; }),
               es.end());
    }
    return automata::is_empty(r);
  };
  // The propositions some guard needs at once that never hold together.
  auto never_together = [&](const automata::Nba& nba) {
    std::set<std::string> out;
    for (const auto& es : nba.out)
      for (const automata::NbaEdge& e : es)
        for (const automata::Cube& c : automata::cube_guard(e.guard, props).cubes) {
          bool ok = false;
          for (world::Label l : seen) ok = ok || ((l & c.pos) == c.pos && (l & c.neg) == 0);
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
  bool conjunct_blocked = false;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    automata::Nba nba = automata::translate(cs[i]);
    if (automata::is_empty(nba) || !restricted_empty(nba)) continue;
    conjunct_blocked = true;
    std::string why = never_together(nba);
    d.error(lm->spec, m.conjuncts[i].span,
            "conjunct " + std::to_string(i + 1) + " cannot be satisfied on this map" +
                (why.empty() ? std::string(": the labels it needs never occur")
                             : ": it needs " + why + " at once, which never hold together here"));
  }
  if (!conjunct_blocked && sat.example && restricted_empty(sat.nba)) {
    std::string why = never_together(sat.nba);
    d.error(lm->spec, task_span,
            "the task cannot be satisfied on this map" +
                (why.empty() ? std::string(": the labels it needs never occur together")
                             : ": every way to satisfy it needs " + why + " at once"));
  }
  return d;
}

}  // namespace vrpc::verify
