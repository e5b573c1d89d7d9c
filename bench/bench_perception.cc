// bench_perception: the per-frame perception pipeline on a rendered 320×240
// depth frame with 5 detector boxes (two people, a doctor, two cans), and
// DBSCAN (nanoflann k-d tree) on 50k points. Targets (TARGETS.md "Runtime and
// perception"): the per-frame pipeline under 10 ms; DBSCAN on 50k points
// about 65 ms with nanoflann; hull + centroid of 10 clusters about 11 ms.
//
//   build/bin/bench_perception [--frames N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "bench/bench_timing.h"
#include "runtime/perception/box_lifting.h"
#include "runtime/perception/cluster_summary.h"
#include "runtime/perception/dbscan.h"
#include "runtime/perception/perception.h"
#include "runtime/perception/synthetic_scene.h"

using namespace vrpc::perception;
namespace bench = vrpc::bench;

namespace {

using bench::Clock;
using bench::cpu_ms;
using bench::ms_since;
using bench::quantile;

/// The scene at time t: two people walking (one near), a doctor, two cans, walls.
SyntheticScene scene_at(double t) {
  SyntheticScene s;
  s.cylinders.push_back({"person", {1.6, -0.6 + 0.5 * t}, 0.2, 0, 1.75});  // near: a big box
  s.cylinders.push_back({"person", {4.5, 1.5 - 0.8 * t}, 0.2, 0, 1.7});
  s.cylinders.push_back({"doctor", {3.2, 0.9}, 0.2, 0, 1.8});
  s.cylinders.push_back({"can", {3.0, -1.6}, 0.04, 0, 0.12});
  s.cylinders.push_back({"can", {3.8, -0.2}, 0.04, 0, 0.12});
  s.boxes.push_back({"", {6, -5, 0}, {6.2, 5, 2.5}});
  s.boxes.push_back({"", {0, 2.8, 0}, {6, 3.0, 2.5}});
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 300;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: bench_perception [--frames N]\n");
      return 2;
    }
  }

  // 1. Per-frame pipeline. Frames are rendered up front (not timed), 10 Hz.
  const Eigen::Isometry3d cam = camera_pose({0, 0, 1.0}, 0.0, 0.2);
  std::vector<Frame> rendered;
  for (int i = 0; i < 50; ++i) {
    RenderOptions opt;
    opt.depth_noise = 0.01;
    opt.seed = 7 + i;
    rendered.push_back(render(scene_at(0.1 * (i % 25)), cam, 0, opt));
  }
  {
    // The boxes of one frame, one by one (what the pipeline's DBSCAN sees).
    const Frame& f = rendered[0];
    const PerceptionConfig pc;
    std::printf("Boxes of frame 0\n%-8s %9s %7s %6s %7s %8s %9s\n", "class", "box_px", "points",
                "stride", "eps", "clusters", "dbscan_ms");
    for (const DetectionBox& b : f.boxes) {
      const BoxPoints bp = lift_box(f, b, pc.lifting);
      if (bp.points.empty()) continue;
      std::vector<double> r;
      for (const auto& q : bp.points) r.push_back((q - cam.translation()).norm());
      std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
      DbscanConfig dc = pc.dbscan;
      dc.eps =
          std::max(dc.eps, pc.eps_pixel_spacings * bp.stride * r[r.size() / 2] / f.intrinsics.fx);
      double best = 1e18;
      Clustering cl;
      for (int k = 0; k < 5; ++k) {
        const auto t0 = Clock::now();
        cl = dbscan(bp.points, dc);
        best = std::min(best, ms_since(t0));
      }
      std::printf("%-8s %9d %7zu %6d %7.3f %8d %9.3f\n", b.object_class.c_str(),
                  (b.x1 - b.x0) * (b.y1 - b.y0), bp.points.size(), bp.stride, dc.eps,
                  cl.cluster_count(), best);
    }
    std::printf("\n");
  }
  std::vector<PriorInstance> priors = {{"doctor", "doctor", {3.2, 0.9}, 1.0, true, 1.2},
                                       {"can_b", "can", {3.8, -0.2}, 0.5, false, 0.06}};
  Perception p({}, priors);
  std::vector<double> cpu, total, lift, cluster, hull, cyl, track, world;
  std::size_t boxes = 0, points = 0, observations = 0;
  for (int i = 0; i < frames; ++i) {
    Frame f = rendered[i % rendered.size()];
    f.time = 0.1 * i;
    const double c0 = cpu_ms();
    const PerceptionResult r = p.process(f);
    cpu.push_back(cpu_ms() - c0);
    boxes += f.boxes.size();
    observations += r.observations.size();
    for (const auto& o : r.observations) points += o.box_points;
    const StageTimings& t = r.timings;
    total.push_back(t.total_us / 1e3), lift.push_back(t.lift_us / 1e3);
    cluster.push_back(t.cluster_us / 1e3), hull.push_back(t.hull_us / 1e3);
    cyl.push_back(t.cylinder_us / 1e3), track.push_back(t.track_us / 1e3);
    world.push_back(t.world_us / 1e3);
  }
  std::printf("Per-frame pipeline: 320x240 depth, %.1f boxes/frame, %.0f points/frame, %d frames\n",
              static_cast<double>(boxes) / frames, static_cast<double>(points) / frames, frames);
  std::printf("%-10s %9s %9s %9s\n", "stage", "median_ms", "p95_ms", "max_ms");
  auto row = [](const char* name, const std::vector<double>& v) {
    std::printf("%-10s %9.3f %9.3f %9.3f\n", name, quantile(v, 0.5), quantile(v, 0.95),
                quantile(v, 1.0));
  };
  row("lift", lift);
  row("dbscan", cluster);
  row("hull", hull);
  row("cylinder", cyl);
  row("track", track);
  row("world", world);
  row("total", total);
  row("total_cpu", cpu);
  const double med = quantile(total, 0.5), p95 = quantile(total, 0.95);
  std::printf(
      "(stages: wall time from PerceptionResult::timings; total_cpu: this thread's CPU time)\n");
  const double cmed = quantile(cpu, 0.5), cp95 = quantile(cpu, 0.95);
  std::printf(
      "target total < 10 ms: wall median %s, wall p95 %s; cpu median %s, cpu p95 %s (%.1f "
      "observations/frame)\n\n",
      med < 10 ? "met" : "NOT met", p95 < 10 ? "met" : "NOT met", cmed < 10 ? "met" : "NOT met",
      cp95 < 10 ? "met" : "NOT met", static_cast<double>(observations) / frames);

  // 2. DBSCAN on 50k points: (a) a full lifted depth frame (floor, walls,
  // people), (b) 10 Gaussian blobs plus uniform noise.
  std::printf(
      "DBSCAN (nanoflann k-d tree), best of 5 runs; hulls: centroid + hull of the 10 largest "
      "clusters\n");
  std::printf("%-34s %7s %6s %8s %8s %9s %9s %9s | %s\n", "cloud", "points", "eps", "nbrs/pt",
              "clusters", "dbscan_ms", "cpu_ms", "hulls_ms", "target");
  auto run = [](const char* name, const std::vector<Eigen::Vector3d>& pts, DbscanConfig dc) {
    double best = 1e18, best_cpu = 1e18, best_hull = 1e18;
    Clustering cl;
    for (int k = 0; k < 5; ++k) {
      auto t0 = Clock::now();
      const double c0 = cpu_ms();
      cl = dbscan(pts, dc);
      best = std::min(best, ms_since(t0));
      best_cpu = std::min(best_cpu, cpu_ms() - c0);
      // Hull + centroid of the 10 largest clusters.
      std::vector<int> order(cl.cluster_count());
      for (int c = 0; c < cl.cluster_count(); ++c) order[c] = c;
      std::sort(order.begin(), order.end(),
                [&](int a, int b) { return cl.sizes[a] > cl.sizes[b]; });
      order.resize(std::min<std::size_t>(order.size(), 10));
      t0 = Clock::now();
      for (int c : order) (void)summarize_cluster(pts, cl.labels, c, true);
      best_hull = std::min(best_hull, ms_since(t0));
    }
    std::printf("%-34s %7zu %6.3f %8.1f %8d %9.1f %9.1f %9.2f | %s\n", name, pts.size(), dc.eps,
                static_cast<double>(cl.neighbour_visits) / pts.size(), cl.cluster_count(), best,
                best_cpu, best_hull,
                best_cpu < 65 ? "cpu ~65 ms met"
                              : (best_cpu < 100 ? "cpu ~65 ms roughly met" : "cpu ~65 ms NOT met"));
  };
  {
    SyntheticScene s = scene_at(0);
    RenderOptions opt;
    opt.depth_noise = 0.01;
    const Frame f = render(s, cam, 0, opt);
    LiftingConfig lc;
    lc.floor_z = -1;
    lc.max_z = 10;
    lc.max_samples = 0;
    lc.target_spacing = 0;
    std::vector<Eigen::Vector3d> pts = lift_box(f, {"all", 1, 0, 0, 320, 240}, lc).points;
    std::mt19937 rng(3);
    std::shuffle(pts.begin(), pts.end(), rng);
    pts.resize(std::min<std::size_t>(pts.size(), 50000));
    run("depth frame (floor, walls, people)", pts, {0.05, 10});
    run("depth frame (floor, walls, people)", pts, {0.03, 10});
  }
  {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> room(-5, 5), height(0, 2);
    std::normal_distribution<double> blob(0, 0.15);
    std::vector<Eigen::Vector3d> pts;
    for (int b = 0; b < 10; ++b) {
      const Eigen::Vector3d c(room(rng), room(rng), height(rng));
      for (int i = 0; i < 4500; ++i)
        pts.push_back(c + Eigen::Vector3d(blob(rng), blob(rng), blob(rng)));
    }
    while (pts.size() < 50000) pts.emplace_back(room(rng), room(rng), height(rng));
    run("10 blobs (sigma 0.15 m) + noise", pts, {0.05, 10});
  }
  return 0;
}
