#include "tests/support/mission_property.h"

#include <chrono>

#include "compiler/automata/emptiness.h"
#include "compiler/automata/map_language.h"
#include "compiler/automata/translate.h"
#include "compiler/ltl/print.h"
#include "compiler/pipeline/compile.h"
#include "compiler/planner/reference.h"
#include "compiler/planner/world_workspace.h"
#include "compiler/spec/parse.h"
#include "compiler/world/map_letters.h"
#include "verify/bundle_check.h"
#include "verify/lint.h"

namespace vrpc::testing {

const char* to_string(MissionAnswer a) {
  switch (a) {
    case MissionAnswer::kBundle: return "bundle";
    case MissionAnswer::kInfeasible: return "infeasible";
    case MissionAnswer::kTimeout: return "timeout";
    case MissionAnswer::kError: return "error";
  }
  return "?";
}

MissionCheck check_mission(const std::string& spec_path, const world::World& w,
                           const MissionCheckOptions& opts) {
  auto t0 = std::chrono::steady_clock::now();
  MissionCheck out;
  pipeline::CompileOptions co;
  co.spec_path = spec_path;
  co.params.seed = static_cast<double>(opts.seed);
  co.termination = {opts.iterations, opts.time_limit};
  pipeline::CompileResult r = pipeline::compile(co);
  out.explanation = r.explanation;
  auto done = [&] {
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  if (r.outcome == pipeline::Outcome::kError) {
    out.answer = MissionAnswer::kError;
    out.disagreements.push_back("compile failed: " + render_to_string(r.diags));
    return done();
  }
  if (r.outcome == pipeline::Outcome::kBundle) {
    out.answer = MissionAnswer::kBundle;
    std::string path = spec_path + ".bundle.json";
    bundle::write_bundle(path, *r.bundle);
    verify::BundleCheck vc = verify::verify_bundle_file(path);
    if (!vc.verdict)
      out.disagreements.push_back("verify cannot read the bundle: " + render_to_string(vc.diags));
    else
      for (const std::string& x : vc.verdict->violations)
        out.disagreements.push_back("verify rejects the bundle: " + x);
    Diagnostics ld = verify::lint_mission(spec_path);
    if (ld.has_errors())
      out.disagreements.push_back("lint reports errors on a mission that compiled:\n" +
                                  render_to_string(ld));
    return done();
  }
  out.answer = r.status == planner::PlanStatus::kInfeasible ? MissionAnswer::kInfeasible
                                                            : MissionAnswer::kTimeout;
  if (out.answer == MissionAnswer::kTimeout && !opts.reference_on_timeout) return done();
  spec::MissionParse mp = spec::parse_mission(SourceFile::read(spec_path));
  if (!mp.mission) {
    out.disagreements.push_back("the mission compile read no longer parses");
    return done();
  }
  const ltl::Formula task = mp.mission->task;
  automata::Nba nba = automata::translate(task);
  {
    std::vector<ltl::Formula> props = ltl::atomic_propositions(task);
    world::TaskLabeling lab(w, props);
    world::MapLetters ml = world::map_letters(lab);
    automata::MapSatisfiability ms = automata::satisfiable_over(nba, props, ml.letters, ml.start);
    out.map_rules_out = ms.verdict != automata::MapVerdict::kSatisfiable;
    if (out.answer == MissionAnswer::kInfeasible && !out.map_rules_out)
      out.disagreements.push_back(
          "compile says infeasible (" + r.explanation +
          ") but the automaton restricted to the map's letters accepts " +
          automata::to_string(ms.example->word));
  }
  // An empty automaton (an unsatisfiable task) has no product to search.
  if (!automata::is_empty(nba)) {
    planner::WorldWorkspace ws(w, nba.aps);
    planner::ReferenceOptions ro;
    ro.cell = opts.reference_cell;
    planner::ReferenceResult ref = planner::reference_optimum(nba, ws, w.start(), 1.0, ro);
    out.reference_run = true;
    out.reference_found = ref.found;
    if (ref.found && out.answer == MissionAnswer::kInfeasible)
      out.disagreements.push_back("compile says infeasible (" + r.explanation +
                                  ") but the reference planner finds a lasso of cost " +
                                  std::to_string(ref.cost) + " m");
  }
  return done();
}

}  // namespace vrpc::testing
