// vrpc verify BUNDLE [--spec S --map M]: re-check a mission bundle
// independently of the planner that produced it.
#include <iostream>

#include "compiler/cli/cli.h"
#include "verify/bundle_check.h"

namespace vrpc::cli {

namespace {

struct VerifyOptions {
  std::string bundle;
  std::string spec;
  std::string map;
};

int run_verify(const VerifyOptions& o, const GlobalOptions& g) {
  verify::BundleCheck c = verify::verify_bundle_file(o.bundle, o.spec, o.map);
  print_diagnostics(c.diags, g);
  if (!c.verdict) return kError;
  const verify::BundleVerdict& v = *c.verdict;
  if (v.ok()) {
    std::cout << "vrpc: " << o.bundle << ": verified\n";
    for (const std::string& p : v.passed) std::cout << "  ok: " << p << '\n';
    return kOk;
  }
  std::cout << "vrpc: " << o.bundle << ": " << v.violations.size() << " violation"
            << (v.violations.size() == 1 ? "" : "s") << '\n';
  for (const std::string& p : v.passed) std::cout << "  ok: " << p << '\n';
  for (const std::string& x : v.violations) std::cout << "  FAIL: " << x << '\n';
  return kNegative;
}

}  // namespace

Action register_verify(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<VerifyOptions>();
  app.add_option("bundle", o->bundle, "Mission bundle (JSON) written by vrpc compile")->required();
  app.add_option("--spec", o->spec, "Mission file to check against (default: the bundle's)");
  app.add_option("--map", o->map, "Map to check against (default: the bundle's)");
  app.footer(
      "Checks, without the planner: the bundle is well formed and not stale (spec and map\n"
      "SHA-256), every segment is collision-free (loop closure included), the lasso's word,\n"
      "recomputed from the map, satisfies the task by LTL semantics, the bundle's automaton\n"
      "agrees, subgoal targets satisfy their bindings, subgoals chain through NBA edges, avoid\n"
      "sets hold. Exit: 0 verified, 1 a violation (with a counterexample), 2 an error.");
  return [o, &g] { return run_verify(*o, g); };
}

}  // namespace vrpc::cli
