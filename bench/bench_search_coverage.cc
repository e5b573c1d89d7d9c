// bench_search_coverage: region search by coverage (runtime/executive/
// search_coverage.h) on the shipped maps. Prints
//  1. observe() per frame of the simulated camera (320 × 240, noisy depth)
//     at random free poses of each map, and the render for comparison;
//  2. per region, the fraction one turn at the free point nearest the
//     vertex mean shows (today's exploration), and a greedy search from the
//     map's start with the model's turns: observable floor, viewpoints, path, the fraction reached,
//     the time of the observable floor, of the first next_viewpoint() (it builds the candidates)
//     and of the later ones; then the same search with the camera's frames (observe() during each
//     turn);
//  3. the choice rule over all regions: new area / (travel + c) for several
//     c and the largest new area alone, as viewpoints, path and the time at
//     0.8 m/s plus 5.74 s per turn (the executive's look-around).
//
//   build/bin/bench_search_coverage [--frames N]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "bench/bench_timing.h"
#include "compiler/world/map_loader.h"
#include "runtime/backends/prism_scene.h"
#include "runtime/backends/sim_camera.h"
#include "runtime/executive/nav_grid.h"
#include "runtime/executive/nav_grid.h"
#include "runtime/executive/search_coverage.h"

using namespace vrpc;
using executive::CoverageParams;
using executive::NavGrid;
using executive::SearchCoverage;
using executive::Viewpoint;
using world::Point;
namespace bench = vrpc::bench;

namespace {

world::World load(const std::string& name) {
  world::MapParse p =
      world::load_map_file(std::string(VRPC_SOURCE_DIR) + "/maps/" + name + ".yaml");
  if (!p.map) {
    std::fprintf(stderr, "%s", render_to_string(p.diags).c_str());
    std::exit(2);
  }
  return world::World(std::move(*p.map));
}

/// The look-around's time (the executive: 2π / (0.8 · max_yaw_rate) + 0.5 s).
constexpr double kTurnSeconds = 2 * M_PI / (0.8 * 1.5) + 0.5;
constexpr double kSpeed = 0.8;  // m/s, walking with the trot

struct Search {
  int viewpoints = 0;
  double path = 0;
  double fraction = 0;
  double first_ms = 0, later_ms = 0;  // next_viewpoint(), the later ones as a mean
};

Search search(SearchCoverage& cov, const NavGrid& grid, const std::string& region, Point start,
              const std::function<void(Point)>& look) {
  Search s;
  Point pos = start;
  int later = 0;
  while (s.viewpoints < 100) {
    std::vector<double> field = grid.distance_field(pos);
    double t0 = bench::cpu_ms();
    std::optional<Viewpoint> vp = cov.next_viewpoint(region, field);
    double ms = bench::cpu_ms() - t0;
    if (s.viewpoints == 0) {
      s.first_ms = ms;
    } else {
      s.later_ms += ms;
      ++later;
    }
    if (!vp) break;
    s.path += vp->travel;
    pos = vp->point;
    look(pos);
    cov.mark_visited(region, vp->cell);
    ++s.viewpoints;
  }
  if (later) s.later_ms /= later;
  s.fraction = cov.fraction_seen(region);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 300;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: bench_search_coverage [--frames N]\n");
      return 2;
    }
  }
  const char* maps[] = {"hospital", "lab", "hospital_large"};
  backends::CameraModel model;

  std::printf("1. observe() per frame (%d frames per map, random free poses)\n", frames);
  std::printf("%-15s %9s %9s %9s %10s %10s\n", "map", "p50_ms", "p95_ms", "max_ms", "render_ms",
              "new_cells");
  for (const char* name : maps) {
    world::World w = load(name);
    NavGrid grid(w);
    backends::PrismScene scene(w.map(), backends::SolidHeights{});
    backends::SimCamera cam(model, scene);
    SearchCoverage cov(w, grid);
    std::mt19937_64 rng(3);
    std::vector<int> free;
    for (int c = 0; c < grid.width() * grid.height(); ++c)
      if (grid.free(c)) free.push_back(c);
    std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    std::vector<double> obs, ren;
    long added = 0;
    for (int k = 0; k < frames; ++k) {
      Point p = grid.centre(free[pick(rng)]);
      double t0 = bench::cpu_ms();
      backends::CameraRender r = cam.render({p.x, p.y, yaw(rng)}, 0, &rng);
      double t1 = bench::cpu_ms();
      if (k % 50 == 0) cov.reset_all();
      added += cov.observe(r.frame);
      double t2 = bench::cpu_ms();
      ren.push_back(t1 - t0);
      obs.push_back(t2 - t1);
    }
    std::printf("%-15s %9.3f %9.3f %9.3f %10.3f %10.0f\n", name, bench::quantile(obs, 0.5),
                bench::quantile(obs, 0.95), bench::quantile(obs, 1.0), bench::quantile(ren, 0.5),
                static_cast<double>(added) / frames);
  }

  std::printf("\n2. Greedy search of each region from the start (model turns | camera frames)\n");
  std::printf("%-15s %-3s %7s %7s %6s %7s %4s %7s %6s %8s %8s %8s | %4s %7s %6s\n", "map", "reg",
              "floor", "observ", "1turn", "obs_ms", "vps", "path_m", "frac", "first_ms", "next_ms",
              "time_s", "vps", "path_m", "frac");
  for (const char* name : maps) {
    world::World w = load(name);
    NavGrid grid(w);
    backends::PrismScene scene(w.map(), backends::SolidHeights{});
    backends::SimCamera cam(model, scene);
    for (const world::Region& r : w.map().regions) {
      SearchCoverage cov(w, grid);
      double t0 = bench::cpu_ms();
      executive::RegionCoverage c = cov.coverage(r.name);
      double obs_ms = bench::cpu_ms() - t0;
      SearchCoverage one(w, grid);  // today: one turn at the free point nearest the vertex mean
      one.observe_turn(executive::region_point(w, grid, r));
      Search s = search(cov, grid, r.name, w.start(), [&](Point p) { cov.observe_turn(p); });
      SearchCoverage cov_f(w, grid);
      std::mt19937_64 rng(9);
      const int n = static_cast<int>(std::ceil(2 * M_PI / (0.8 * 1.5) * model.rate));
      Search f = search(cov_f, grid, r.name, w.start(), [&](Point p) {
        for (int k = 0; k < n; ++k)
          cov_f.observe(cam.render({p.x, p.y, 2 * M_PI * k / n}, 0.2 * k, &rng).frame);
      });
      std::printf(
          "%-15s %-3s %7.1f %7.1f %6.3f %7.1f %4d %7.1f %6.3f %8.1f %8.2f %8.1f | %4d %7.1f "
          "%6.3f\n",
          name, r.name.c_str(), c.floor_cells * c.cell_area, c.observable_cells * c.cell_area,
          one.fraction_seen(r.name), obs_ms, s.viewpoints, s.path, s.fraction, s.first_ms,
          s.later_ms, s.path / kSpeed + s.viewpoints * kTurnSeconds, f.viewpoints, f.path,
          f.fraction);
    }
  }

  {
    // A mission that forbids standing in C (`G !C`): C is observable through its doors only.
    world::World w = load("hospital");
    NavGrid grid(w);
    const world::Region& c_room = *w.map().find_region("C");
    std::printf("\n2b. hospital with C forbidden (standing outside C only)\n");
    std::printf("%-3s %7s %7s %7s %4s %7s %6s %8s %8s\n", "reg", "floor", "observ", "obs_ms", "vps",
                "path_m", "frac", "first_ms", "next_ms");
    for (const world::Region& r : w.map().regions) {
      SearchCoverage cov(w, grid);
      cov.set_standing({[&](int c) { return !w.in_region(c_room, grid.centre(c)); }, {}});
      double t0 = bench::cpu_ms();
      executive::RegionCoverage c = cov.coverage(r.name);
      double obs_ms = bench::cpu_ms() - t0;
      Search s = search(cov, grid, r.name, w.start(), [&](Point p) { cov.observe_turn(p); });
      std::printf("%-3s %7.1f %7.1f %7.1f %4d %7.1f %6.3f %8.1f %8.2f\n", r.name.c_str(),
                  c.floor_cells * c.cell_area, c.observable_cells * c.cell_area, obs_ms,
                  s.viewpoints, s.path, s.fraction, s.first_ms, s.later_ms);
    }
  }

  std::printf("\n3. Choice rule, all %s regions summed (model turns)\n", "shipped");
  std::printf("%-28s %5s %8s %8s %8s\n", "rule", "vps", "path_m", "time_s", "min_frac");
  struct Rule {
    const char* name;
    double cost;
  };
  const Rule rules[] = {{"area / (travel + 0.5 m)", 0.5},
                        {"area / (travel + 2 m)", 2.0},
                        {"area / (travel + 5 m)", 5.0},
                        {"area / (travel + 10 m)", 10.0},
                        {"largest area", 1e9}};
  for (const Rule& rule : rules) {
    int vps = 0;
    double path = 0, min_frac = 1;
    for (const char* name : maps) {
      world::World w = load(name);
      NavGrid grid(w);
      for (const world::Region& r : w.map().regions) {
        CoverageParams p;
        p.viewpoint_cost = rule.cost;
        SearchCoverage cov(w, grid, p);
        Search s = search(cov, grid, r.name, w.start(), [&](Point q) { cov.observe_turn(q); });
        vps += s.viewpoints;
        path += s.path;
        min_frac = std::min(min_frac, s.fraction);
      }
    }
    std::printf("%-28s %5d %8.1f %8.1f %8.3f\n", rule.name, vps, path,
                path / kSpeed + vps * kTurnSeconds, min_frac);
  }
  return 0;
}
