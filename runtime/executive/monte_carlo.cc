#include "runtime/executive/monte_carlo.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include "runtime/backends/kinematic_backend.h"
#include "runtime/executive/label_field.h"
#include "runtime/executive/nba_runs.h"
#include "runtime/executive/product.h"

namespace vrpc::executive {

namespace {

/// World construction (CGAL, FCL) is serialized; queries run in parallel on
/// each thread's own copies.
std::mutex& build_mutex() {
  static std::mutex mu;
  return mu;
}

}  // namespace

std::uint64_t run_seed(std::uint64_t seed, int index) {
  // splitmix64 of (seed, index): distinct, well-mixed seeds per run.
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(index) + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

OracleVerdict oracle(const MissionModel& mission, const backends::Scenario& truth, int cycles) {
  // The true free space: the map's, less the solid objects that stand still
  // (an extra can in a doorway closes it for the oracle too), with no
  // safety margin and the objects' shapes inscribed: the oracle is never
  // stricter than the world (where the robot got through, a way existed).
  world::Map map = mission.world().map();
  for (const backends::SimInstance& si : truth.instances) {
    if (!si.solid || si.route || !si.present_at(0)) continue;
    world::Obstacle ob;
    ob.name = si.id;
    const backends::Shape& sh = si.shape;
    if (sh.kind == backends::Shape::kCylinder) {
      for (int k = 0; k < 8; ++k) {
        double a = 2 * M_PI * k / 8, r = sh.radius;  // the octagon inside the circle
        ob.polygon.push_back({si.position.x + r * std::cos(a), si.position.y + r * std::sin(a)});
      }
    } else {
      double c = std::cos(sh.yaw), s = std::sin(sh.yaw), hx = 0.5 * sh.size_x, hy = 0.5 * sh.size_y;
      for (auto [u, v] : {std::pair{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}})
        ob.polygon.push_back({si.position.x + c * u - s * v, si.position.y + s * u + c * v});
    }
    map.obstacles.push_back(std::move(ob));
  }
  std::unique_ptr<world::World> true_world;
  {
    std::lock_guard<std::mutex> lock(build_mutex());  // World construction is serialized
    true_world = std::make_unique<world::World>(std::move(map));
  }
  NavGrid grid(*true_world, 0.1, 0.0);  // no margin along walls
  Knowledge k(mission);
  // The true world: every prior instance where it really is (or missing),
  // extra instances added; nothing left to search.
  for (const backends::SimInstance& si : truth.instances) {
    KnownInstance* known = k.find(si.id);
    if (!known) known = &k.add(si.id, si.object_class, si.position);
    known->position = si.position;
    known->missing = !si.present_at(0);
  }
  for (const world::Region& r : mission.world().map().regions) k.mark_searched(r.name);
  LabelField field(mission, grid);
  field.update(k);
  Product product(mission, field, grid);
  OracleVerdict v;
  const world::Point x0 = truth.start.position();
  const Letter l0 = field.at(x0).may;
  NbaRuns runs(mission);
  if (!runs.read(l0)) return v;  // the start's own letter breaks the task
  Product::Start st{runs.states(), x0, l0};
  v.feasible = product.accepting_cycle_reachable(st, SearchMode::kNone);
  if (!v.feasible) return v;
  if (runs.accepting_hold(l0)) {
    v.length = 0;
    return v;
  }
  double total = 0;
  int visits = cycles > 0 ? 1 + cycles : 1;
  for (int i = 0; i < visits; ++i) {
    std::optional<ProductPath> r = product.route_to_acceptance(st, SearchMode::kNone);
    if (!r) return v;  // (cannot happen when feasible, but a length is then unknown)
    total += r->cost;
    const ProductNode& end = r->nodes.back();
    const Letter l = field.label_of_cell(end.cell).may;
    st = Product::Start{{end.q}, grid.centre(end.cell), l};
    const automata::CubeGuard* loop = mission.guard(end.q, end.q);
    if (mission.accepting(end.q) && loop && loop->holds(l)) break;  // may stay there forever
  }
  v.length = total;
  return v;
}

std::vector<SimRun> monte_carlo(const MissionModel& mission, const backends::Scenario& base,
                                const SimOptions& options,
                                const std::function<void(int done)>& progress) {
  std::vector<SimRun> runs(options.runs);
  std::atomic<int> next{0};
  std::mutex done_mu;
  int done = 0;
  auto worker = [&] {
    std::unique_ptr<MissionModel> own;
    {
      std::lock_guard<std::mutex> lock(build_mutex());
      own = std::make_unique<MissionModel>(mission.with_own_world());
    }
    for (int i = next++; i < options.runs; i = next++) {
      backends::Scenario sc =
          backends::vary_scenario(base, run_seed(options.seed, i), options.variation);
      std::unique_ptr<backends::Backend> backend;
      {
        std::lock_guard<std::mutex> lock(build_mutex());
        if (options.backend)
          backend = options.backend(sc);
        else
          backend = std::make_unique<backends::KinematicBackend>(sc);
      }
      std::unique_ptr<EventLog> own_log =
          options.log_dir.empty() ? std::make_unique<EventLog>()
                                  : std::make_unique<EventLog>(options.log_dir + "/run_" +
                                                               std::to_string(i) + ".jsonl");
      EventLog& log = *own_log;
      log.set_keep(false);
      RunOptions ro = options.run;
      Executive ex(*own, *backend, log, ro);
      SimRun r;
      r.index = i;
      r.outcome = ex.run();
      OracleVerdict ov = oracle(*own, sc, ro.cycles);
      r.oracle_feasible = ov.feasible;
      r.oracle_length = ov.length;
      r.perception_ms = r.outcome.perception_ms;
      runs[i] = r;
      std::lock_guard<std::mutex> lock(done_mu);
      ++done;
      if (progress) progress(done);
    }
  };
  int jobs = std::max(1, std::min(options.jobs, options.runs));
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
  }
  return runs;
}

}  // namespace vrpc::executive
