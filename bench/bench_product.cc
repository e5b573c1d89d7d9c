// bench_product: the executive's product of the NBA with the navigation grid
// (runtime/executive/product.h) on the shipped missions and maps. For each
// mission: the grid and the product's size, then CPU milliseconds (median and
// largest over random robot positions and NBA states) of
//   - LabelField::update (every camera frame that changes the knowledge),
//   - a route to the next accepting visit (re-choosing the NBA path: the
//     known world, then with exploration), a step's navigation (reach),
//   - the accepting-cycle check (outcomes: completion, infeasibility),
//   - the shield's check of one motion command,
// and the cost of setting up a run (NavGrid, LabelField, Product, coverage).
// Target: a re-choice (route) in milliseconds on the shipped maps.
//
//   build/bin/bench_product [--samples N]
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "bench/bench_timing.h"
#include "compiler/pipeline/compile.h"
#include "runtime/executive/knowledge.h"
#include "runtime/executive/label_field.h"
#include "runtime/executive/mission_model.h"
#include "runtime/executive/nba_runs.h"
#include "runtime/executive/product.h"
#include "runtime/executive/search_coverage.h"
#include "runtime/executive/shield.h"

using namespace vrpc;
using namespace vrpc::executive;
namespace bench = vrpc::bench;

namespace {

struct Case {
  const char* name;  // table label
  const char* spec;  // mission file under VRPC_SOURCE_DIR, or a task on a map
  const char* task;  // nullptr: the spec's own task
  const char* map;
};

std::string bundle_for(const Case& c) {
  std::string spec = std::string(VRPC_SOURCE_DIR) + "/" + c.spec;
  if (c.task) {
    spec = "/tmp/bench_product_" + std::string(c.name) + ".mission";
    std::FILE* f = std::fopen(spec.c_str(), "w");
    std::fprintf(f, "mission m\nmap \"%s/maps/%s.yaml\"\ntask %s\n", VRPC_SOURCE_DIR, c.map, c.task);
    std::fclose(f);
  }
  pipeline::CompileOptions o;
  o.spec_path = spec;
  planner::set_param(o.params, "seed", 1);
  o.termination = {6000, 10.0};
  pipeline::CompileResult r = pipeline::compile(o);
  if (r.outcome != pipeline::Outcome::kBundle) {
    std::fprintf(stderr, "bench_product: %s does not compile: %s\n%s", c.name, r.explanation.c_str(),
                 render_to_string(r.diags).c_str());
    std::exit(2);
  }
  std::string out = "/tmp/bench_product_" + std::string(c.name) + ".bundle.json";
  bundle::write_bundle(out, *r.bundle);
  return out;
}

struct Stat {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double med() const { return bench::quantile(v, 0.5); }
  double max() const { return bench::quantile(v, 1.0); }
};

}  // namespace

int main(int argc, char** argv) {
  int samples = 40;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--samples") && i + 1 < argc) samples = std::atoi(argv[++i]);
  const Case cases[] = {
      {"hospital", "specs/hospital.mission", nullptr, "hospital"},
      {"lab", "specs/lab.mission", nullptr, "lab"},
      {"hospital_large", "specs/hospital_large.mission", nullptr, "hospital_large"},
      {"safe_GF_A_C_G!B", "", "G F A & G F C & G !B", "hospital"},
      {"until_!C_U_doctor", "", "G F nurse^{A} & (!C U doctor) & G F can", "hospital"},
  };
  std::printf("bench_product: CPU ms, median / max over %d samples (random free position, state)\n\n",
              samples);
  std::printf("%-20s %8s %6s %8s | %13s %13s %13s %13s %13s %11s | %8s\n", "mission", "cells",
              "states", "classes", "field update", "route known", "route explore", "reach step",
              "accept cycle", "shield", "setup");
  for (const Case& c : cases) {
    std::string b = bundle_for(c);
    Diagnostics d;
    std::optional<MissionModel> m = MissionModel::load(b, "", d);
    if (!m) {
      std::fprintf(stderr, "%s", render_to_string(d).c_str());
      return 2;
    }
    double t0 = bench::cpu_ms();
    NavGrid grid(m->world());
    LabelField field(*m, grid);
    Knowledge k(*m);
    field.update(k);
    Product product(*m, field, grid);
    SearchCoverage coverage(m->world(), grid);
    const double setup = bench::cpu_ms() - t0;
    std::vector<int> free;
    for (int cell = 0; cell < grid.width() * grid.height(); ++cell)
      if (grid.free(cell)) free.push_back(cell);
    std::mt19937_64 rng(7);
    Stat upd, known, explore, reach, cycle, shield;
    for (int s = 0; s < samples; ++s) {
      world::Point x = grid.centre(free[rng() % free.size()]);
      State q = static_cast<State>(rng() % static_cast<std::uint64_t>(m->num_states()));
      Letter l = field.at(x).may;
      // Perception moved an instance a little: the field follows.
      if (!k.instances().empty()) {
        KnownInstance& inst = const_cast<KnownInstance&>(k.instances()[rng() % k.instances().size()]);
        inst.position.x += 0.05;
      }
      t0 = bench::cpu_ms();
      field.update(k);
      product.refresh();
      upd.add(bench::cpu_ms() - t0);
      Product::Start st{{q}, x, l};
      t0 = bench::cpu_ms();
      std::optional<ProductPath> r = product.route_to_acceptance(st, SearchMode::kNone);
      known.add(bench::cpu_ms() - t0);
      t0 = bench::cpu_ms();
      product.route_to_acceptance(st, SearchMode::kUnknown);
      explore.add(bench::cpu_ms() - t0);
      if (r && !r->reads.empty()) {
        const ReadEvent& e = r->reads.front();
        t0 = bench::cpu_ms();
        product.reach(st, Product::ReachGoal{e.from, e.to, SearchMode::kNone, -1});
        reach.add(bench::cpu_ms() - t0);
      }
      t0 = bench::cpu_ms();
      product.accepting_cycle_reachable(st, SearchMode::kNone);
      cycle.add(bench::cpu_ms() - t0);
      t0 = bench::cpu_ms();
      shield_check(product, field, {q}, l, x, {0.8, 0.0}, 0.05, backends::MotionEnvelope{});
      shield.add(bench::cpu_ms() - t0);
    }
    std::printf("%-20s %8d %6d %8d | %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.1f %6.1f %5.3f %5.3f | %8.1f\n",
                c.name, grid.width() * grid.height(), m->num_states(), field.num_classes(), upd.med(),
                upd.max(), known.med(), known.max(), explore.med(), explore.max(), reach.med(),
                reach.max(), cycle.med(), cycle.max(), shield.med(), shield.max(), setup);
  }
  return 0;
}
