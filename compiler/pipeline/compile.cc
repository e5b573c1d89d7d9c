#include "compiler/pipeline/compile.h"

#include "compiler/front/load.h"

#include <cmath>

#include "compiler/automata/emptiness.h"
#include "compiler/automata/hoa.h"
#include "compiler/automata/map_language.h"
#include "compiler/automata/translate.h"
#include "compiler/common/sha256.h"
#include "compiler/ltl/print.h"
#include "compiler/planner/decompose.h"
#include "compiler/planner/nba_view.h"
#include "compiler/planner/world_workspace.h"
#include "compiler/world/map_letters.h"

namespace vrpc::pipeline {

namespace {

using automata::Letter;

std::string mask_names(Letter m, const std::vector<ltl::Formula>& props, bool negated = false) {
  std::string out;
  for (std::size_t i = 0; i < props.size(); ++i)
    if ((m >> i) & 1) out += (out.empty() ? "" : " & ") + std::string(negated ? "!" : "") +
                             ltl::to_string(props[i]);
  return out;
}

bundle::XY xy(planner::Point p) { return {p.x, p.y}; }

/// A cube in Spot syntax: the positive literals, then the negated ones
/// (`doctor & !C`), `1` when empty.
std::string cube_string(const automata::Cube& c, const std::vector<ltl::Formula>& props) {
  std::string pos = mask_names(c.pos, props), neg = mask_names(c.neg, props, true);
  return pos.empty() ? (neg.empty() ? "1" : neg) : (neg.empty() ? pos : pos + " & " + neg);
}

}  // namespace

CompileResult compile(const CompileOptions& opts, const Progress& progress) {
  CompileResult r;
  // parse, load the map, resolve
  std::optional<front::LoadedMission> lm =
      front::load_mission(opts.spec_path, opts.map_path, front::MapUse::kRequired, r.diags);
  if (!lm) return r;
  const spec::Mission& mission = lm->mission;
  const std::shared_ptr<const SourceFile>& spec_src = lm->spec;
  const std::shared_ptr<const SourceFile>& map_src = lm->map_src;
  const std::string& map_path = lm->map_path;
  const world::World& world = *lm->world;

  // translate
  automata::Nba nba = automata::translate(mission.task);
  if (automata::is_empty(nba)) {
    r.outcome = Outcome::kNoPlan;
    r.status = planner::PlanStatus::kInfeasible;
    r.explanation = "the task is unsatisfiable: no behaviour satisfies it (run 'vrpc check " +
                    opts.spec_path + "' for the conflicting conjuncts)";
    return r;
  }

  // plan
  std::unique_ptr<planner::WorldWorkspace> ws;
  try {
    ws = std::make_unique<planner::WorldWorkspace>(world, nba.aps, opts.explore);
  } catch (const std::invalid_argument& e) {
    r.diags.error(spec_src, mission.task_span, e.what());
    return r;
  }
  for (std::size_t i = 0; i < ws->props().size(); ++i)
    if (ws->exploring(i)) r.explored.push_back(ltl::to_string(ws->props()[i]));
  planner::TlRrtStar tl(nba, *ws, world.start(), opts.params);
  planner::PlanStatus status = planner::PlanStatus::kTimeout;
  {
    const std::uint64_t chunk = 500;
    std::uint64_t left = opts.termination.iterations;
    auto t0 = std::chrono::steady_clock::now();
    while (left > 0) {
      double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      double time_left = opts.termination.seconds - elapsed;
      if (time_left <= 0) break;
      std::uint64_t n = std::min(chunk, left);
      status = tl.solve(planner::Termination{n, time_left});
      left -= n;
      if (progress) progress(tl.stats(), tl.best().empty() ? INFINITY : tl.best().cost);
      if (status == planner::PlanStatus::kInfeasible) break;
    }
  }
  r.status = status;
  if (status != planner::PlanStatus::kExact) {
    r.outcome = Outcome::kNoPlan;
    r.explanation = tl.explain();
    if (status == planner::PlanStatus::kTimeout) {
      // Not an answer: say whether the map's letters already rule the task
      // out (what lint and check decide with).
      std::vector<ltl::Formula> props = ltl::atomic_propositions(mission.task);
      if (props.size() <= world::Labeling::kMaxProps) {
        world::MapLetters ml = world::map_letters(world::TaskLabeling(world, props));
        automata::MapSatisfiability ms = automata::satisfiable_over(nba, props, ml.letters, ml.start);
        if (ms.verdict != automata::MapVerdict::kSatisfiable)
          r.explanation += "\n  the map rules the task out (" + std::to_string(ml.grid).substr(0, 3) +
                           " m scan of the letters it produces): " +
                           automata::why_not(ms, props, ml.start) + "; 'vrpc lint " + opts.spec_path +
                           "' says which propositions";
      }
    }
    return r;
  }

  // decompose
  const planner::Lasso& lasso = tl.best();
  planner::NbaView view(nba, *ws);
  std::vector<planner::Subgoal> goals = planner::decompose(lasso, view, *ws);

  // emit
  bundle::Bundle b;
  b.generator = opts.generator;
  b.spec = {opts.spec_path, sha256_hex(spec_src->text())};
  b.spec_text = spec_src->text();
  b.map = {map_path, sha256_hex(map_src->text())};
  b.task = ltl::to_string(mission.task);
  for (ltl::Formula ap : nba.aps) {
    const ltl::Proposition& p = ap.prop();
    bundle::Proposition bp;
    bp.name = p.name;
    bool region = !p.is_bound_object() && world.names().is_region(p.name);
    bp.kind = region ? "region" : "object";
    if (!region) bp.object_class = p.is_bound_object() ? p.object_class : p.name;
    if (p.is_bound_object()) bp.binding = ltl::binding_to_string(p.binding);  // canonical: not the interning order
    b.propositions.push_back(bp);
  }
  b.nba_hoa = automata::to_hoa(nba, b.task);
  for (const planner::LassoStep& s : lasso.prefix)
    b.lasso.prefix.push_back({xy(s.x), static_cast<int>(s.q)});
  for (const planner::LassoStep& s : lasso.suffix)
    b.lasso.suffix.push_back({xy(s.x), static_cast<int>(s.q)});
  b.lasso.prefix_cost = lasso.prefix_cost;
  b.lasso.suffix_cost = lasso.suffix_cost;
  b.lasso.cost = lasso.cost;
  b.lasso.beta = opts.params.beta;
  const std::vector<ltl::Formula>& props = ws->props();
  for (std::size_t k = 0; k < goals.size(); ++k) {
    const planner::Subgoal& g = goals[k];
    bundle::Subgoal s;
    s.index = static_cast<int>(k);
    s.phase = g.phase == planner::Phase::kPrefix ? "prefix" : "suffix";
    s.from = static_cast<int>(g.from);
    s.to = static_cast<int>(g.to);
    for (const planner::FiredEdge& f : g.fired) {
      s.edges.emplace_back(static_cast<int>(f.from), static_cast<int>(f.to));
      s.fired.push_back({static_cast<int>(f.from), static_cast<int>(f.to), cube_string(f.cube, props),
                         static_cast<int>(f.letter), xy(f.at)});
    }
    s.guard = cube_string(g.guard, props);
    for (std::size_t i = 0; i < props.size(); ++i) {
      if (!((g.targets >> i) & 1)) continue;
      bundle::Target t;
      const ltl::Proposition& p = props[i].prop();
      if (const world::Region* reg = ws->labeling().region_of(i)) {
        t = {"region", reg->name, "", xy(g.locate)};
      } else if (ws->exploring(i)) {
        t = {"explore", p.name, p.is_bound_object() ? p.object_class : p.name, xy(g.locate)};
        s.relies_on_exploration = true;
      } else {
        const world::ObjectInstance* best = nullptr;
        for (const world::ObjectInstance* o : ws->labeling().instances_of(i))
          if (!best || distance(o->position, g.locate) < distance(best->position, g.locate))
            best = o;
        t = {"instance", best->id, best->object_class, xy(best->position)};
      }
      s.targets.push_back(t);
    }
    if (s.targets.empty()) s.targets.push_back({"none", "", "", xy(g.locate)});
    for (std::size_t i = 0; i < props.size(); ++i)
      if ((g.avoid >> i) & 1) s.avoid.push_back(props[i].ap_name());
    s.must_fire_immediately = !g.from_has_self_loop;
    s.start = xy(g.start);
    s.locate = xy(g.locate);
    for (planner::Point p : g.path) s.path.push_back(xy(p));
    b.subgoals.push_back(std::move(s));
  }
  b.planner.status = planner::to_string(status);
  for (const planner::ParamSpec& p : planner::planner_param_specs())
    b.planner.params[p.name] = opts.params.*p.field;
  b.planner.params["iterations"] = static_cast<double>(opts.termination.iterations);
  b.planner.params["time_limit"] = opts.termination.seconds;
  const planner::PlannerStats& st = tl.stats();
  b.planner.stats = {{"iterations", static_cast<double>(st.iterations)},
                     {"seconds", st.seconds},
                     {"prefix_nodes", static_cast<double>(st.prefix_nodes)},
                     {"suffix_nodes", static_cast<double>(st.suffix_nodes)},
                     {"suffix_trees", static_cast<double>(st.suffix_trees)},
                     {"first_solution_seconds", st.first_solution_seconds},
                     {"first_solution_iteration", static_cast<double>(st.first_solution_iteration)},
                     {"nba_states", static_cast<double>(nba.num_states())},
                     {"nba_edges", static_cast<double>(nba.num_edges())}};
  for (const planner::CostSample& c : st.history)
    b.planner.history.push_back({static_cast<double>(c.iteration), c.seconds, c.cost});
  r.bundle = std::move(b);
  r.outcome = Outcome::kBundle;
  return r;
}

}  // namespace vrpc::pipeline
