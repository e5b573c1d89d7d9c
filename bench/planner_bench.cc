// bench_planner: TL-RRT* on the paper's maps and tasks against a reference
// optimum computed independently (product of the NBA with a 16-connected
// grid roadmap, compiler/planner/reference.h). Per (map, task), over 20
// seeds: time to the first valid lasso, cost ratio to the reference after
// 0.1 s, 0.5 s and 1 s, iterations per second. Targets (TARGETS.md): first
// lasso under 50 ms on the hospital map; within 5% of the reference in
// under 1 s.
//
//   build/bin/bench_planner [--seeds N] [--cell M]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "compiler/automata/translate.h"
#include "compiler/planner/reference.h"
#include "compiler/planner/tl_rrt_star.h"
#include "compiler/planner/world_workspace.h"
#include "compiler/spec/parse.h"
#include "compiler/world/map_loader.h"

using namespace vrpc;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
double maxof(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}

struct Case {
  const char* spec;
  const char* map;
};

}  // namespace

int main(int argc, char** argv) {
  int seeds = 20;
  double cell = 0.15;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--seeds")) seeds = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--cell")) cell = std::atof(argv[i + 1]);
  }
  const std::string root = VRPC_SOURCE_DIR;
  const Case cases[] = {{"specs/hospital.mission", "maps/hospital.yaml"},
                        {"specs/hospital.mission", "maps/hospital_large.yaml"},
                        {"specs/lab.mission", "maps/lab.yaml"}};
  const double marks[] = {0.1, 0.5, 1.0};
  std::printf("TL-RRT* vs reference optimum (grid %.2f m, 16-connected), %d seeds per case\n", cell,
              seeds);
  std::printf("%-22s %-9s | %9s %7s | %9s %9s | %7s %7s %7s | %9s | %s\n", "map", "task",
              "ref_cost", "ref_s", "first_ms", "first_max", "r@0.1s", "r@0.5s", "r@1s", "iter/s",
              "target");
  for (const Case& c : cases) {
    auto mission = spec::parse_mission(SourceFile::read(root + "/" + c.spec));
    auto mp = world::load_map(SourceFile::read(root + "/" + c.map));
    if (!mission.mission || !mp.map) {
      std::fprintf(stderr, "cannot load %s / %s\n", c.spec, c.map);
      return 2;
    }
    world::World w(std::move(*mp.map));
    automata::Nba nba = automata::translate(mission.mission->task);
    planner::WorldWorkspace ws(w, nba.aps);
    planner::ReferenceOptions ro;
    ro.cell = cell;
    planner::ReferenceResult ref = planner::reference_optimum(nba, ws, w.start(), 1.0, ro);
    std::vector<double> first, rate, ratio[3];
    int failed = 0;
    for (int s = 1; s <= seeds; ++s) {
      planner::PlannerParams p;
      p.seed = s;
      // Set-up (NBA view, geodesic guide) counts toward the first lasso.
      auto t_setup = std::chrono::steady_clock::now();
      planner::TlRrtStar tl(nba, ws, w.start(), p);
      double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_setup).count();
      int mark = 0;
      while (mark < 3) {
        tl.solve(planner::Termination{100, 10});
        double t = tl.stats().seconds;
        while (mark < 3 && t >= marks[mark]) {
          ratio[mark].push_back(tl.best().empty() ? INFINITY : tl.best().cost / ref.cost);
          ++mark;
        }
      }
      if (tl.stats().first_solution_seconds >= 0)
        first.push_back(1000 * (setup + tl.stats().first_solution_seconds));
      else
        ++failed;
      rate.push_back(tl.stats().iterations / tl.stats().seconds);
    }
    std::string task = std::string(c.spec).substr(6);
    task = task.substr(0, task.find('.'));
    bool hospital = std::string(c.map) == "maps/hospital.yaml";
    double r1 = median(ratio[2]);
    std::string target;
    if (hospital) target += median(first) < 50 ? "first<50ms met" : "first<50ms NOT met";
    target += std::string(hospital ? ", " : "") + (r1 <= 1.05 ? "5%@1s met" : "5%@1s NOT met");
    if (failed) target += ", " + std::to_string(failed) + " seed(s) without a lasso";
    std::printf("%-22s %-9s | %9.2f %7.2f | %9.1f %9.1f | %7.3f %7.3f %7.3f | %9.0f | %s\n",
                c.map + 5, task.c_str(), ref.cost, ref.seconds, median(first), maxof(first),
                median(ratio[0]), median(ratio[1]), r1, median(rate), target.c_str());
  }
  std::printf("first_ms includes the planner's set-up (NBA view, geodesic guide); ratios are medians over seeds of best cost / reference cost (below 1: TL-RRT* beat "
              "the grid)\n");
  return 0;
}
