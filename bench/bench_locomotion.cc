// bench_locomotion: the MuJoCo A1 under the locomotion controller against the targets of
// /work/shared/design/TARGETS.md ("Locomotion"): MPC ≥ 50 Hz, controller + simulator faster than
// real time on one core, trot tracks 0.5 m/s with < 10% error, walk climbs stairs, gait switches
// without a fall, no falls over 20 seeds with small pushes. Prints a Markdown table.
//
//   bench_locomotion [--quick | --hospital [SPEED [--trace]]]
//   (--quick: 5 push seeds instead of 20, a shorter trot run; --hospital: only the large
//   hospital's flight from 0.7 m before it; --trace: a line every 0.1 s of the trunk, the feet
//   and their footholds, and the legs' links touching the scene)
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "compiler/world/map_loader.h"
#include "runtime/backends/mujoco_backend.h"

namespace {

using vrpc::backends::MujocoBackend;
using vrpc::backends::MujocoOptions;
using vrpc::backends::StepStatus;
using vrpc::control::GaitKind;

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

struct Run {
  bool fell = false;
  double fell_at = 0;
  double vx_mean = 0, cmd_mean = 0;
  double sim_s = 0, cpu_s = 0, wall_s = 0;
  double climbed = 0;
  int switches = 0;
  std::vector<double> mpc_cpu, mpc_wall;
};

/// Runs `sim` to `duration`, calling `at(t)` before every 20 ms frame; averages vx after 2 s.
template <class F>
Run run(MujocoBackend& sim, double duration, F at) {
  Run r;
  const auto w0 = std::chrono::steady_clock::now();
  double vx = 0, cmd = 0;
  int n = 0;
  while (sim.time() < duration - 1e-9) {
    at(sim.time());
    if (sim.step(0.02) == StepStatus::kFallen) {
      r.fell = true;
      r.fell_at = sim.time();
      break;
    }
    if (sim.time() >= 2.0) {
      vx += sim.body().vx;
      cmd += sim.controller().command().x();
      ++n;
    }
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.vx_mean = n ? vx / n : 0;
  r.cmd_mean = n ? cmd / n : 0;
  r.sim_s = sim.time();
  r.cpu_s = sim.controller_cpu_s() + sim.simulator_cpu_s();
  const auto p = sim.pose();
  r.climbed = sim.scene().ground_height(p.x, p.y) - sim.scene().start_ground;
  r.switches = sim.controller().stats().gait_switches;
  r.mpc_cpu = sim.controller().stats().mpc_cpu_ms;
  r.mpc_wall = sim.controller().stats().mpc_ms;
  return r;
}

const char* ok(bool b) {
  return b ? "yes" : "**no**";
}

}  // namespace

/// One line of a trace every 0.1 s: time, trunk along the flight (y), height above the ground,
/// pitch, vx and the command, and per foot its y, its height above the ground under it and
/// whether it is in stance; then the robot's non-foot geoms touching the world.
void trace_line(const MujocoBackend& sim, double t) {
  if (std::fmod(t + 1e-6, 0.1) > 0.02) return;
  const auto b = sim.body();
  std::printf("%5.2f y %6.3f h %5.3f r %+5.2f p %+5.2f/%+5.2f vx %5.3f cmd %4.2f |", t, b.pos.y(),
              b.height, b.rpy.x(), b.rpy.y(), sim.controller().terrain_pitch(), b.vx,
              sim.controller().command().x());
  const mjModel* m = sim.mj_model();
  const mjData* d = sim.mj_data();
  const char* legs[4] = {"LF", "LH", "RH", "RF"};
  for (int leg = 0; leg < 4; ++leg) {
    const int site = mj_name2id(m, mjOBJ_SITE, (std::string(legs[leg]) + "_foot").c_str());
    const double* x = d->site_xpos + 3 * site;
    const bool st = sim.controller().schedule().in_stance(leg);
    std::printf(" %s %6.3f %+5.3f %c", legs[leg], x[1],
                x[2] - sim.scene().ground_height(x[0], x[1]), st ? 'S' : '.');
    if (!st) std::printf("→%.3f", sim.controller().footholds()[leg].y());
  }
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    for (int g : {c.geom1, c.geom2}) {
      const int body = m->geom_bodyid[g];
      const char* name = mj_id2name(m, mjOBJ_BODY, body);
      if (body > 0 && m->geom_type[g] != mjGEOM_SPHERE && name)
        std::printf(" [%s @y %.3f z %.3f]", name, c.pos[1], c.pos[2]);
    }
  }
  std::printf("\n");
}

/// Walk up the large hospital's flight (rise 1.5 m: 15 steps of 10 cm, tread 0.4 m) from `before`
/// metres before its first step.
Run hospital_flight(double speed, double before = 0.7, bool trace = false) {
  const auto parse = vrpc::world::load_map_file(VRPC_SOURCE_DIR "/maps/hospital_large.yaml");
  if (!parse.map) {
    std::fprintf(stderr, "bench_locomotion: cannot load maps/hospital_large.yaml\n");
    return {};
  }
  vrpc::world::Map m = *parse.map;
  m.robot.start = {21.5, 3.0 - before, M_PI / 2};  // facing up the flight
  MujocoOptions o;
  o.gait = GaitKind::kWalk;
  MujocoBackend sim(m, o);
  sim.command({speed, 0, 0});
  if (!trace) return run(sim, 40, [](double) {});
  return run(sim, 40, [&](double t) { trace_line(sim, t); });
}

void print_hospital(const Run& h, double speed, double before) {
  char fell[64] = "";
  if (h.fell) std::snprintf(fell, sizeof fell, ", fell at %.1f s", h.fell_at);
  std::printf(
      "| walk %.2f m/s up the large hospital's flight (15 × 10 cm, tread 0.4 m) from %.1f m "
      "before it, 40 s | %.2f m of 1.50 m%s, vx %.3f m/s | all | %s |\n",
      speed, before, h.climbed, fell, h.vx_mean, ok(!h.fell && h.climbed >= 1.5 - 1e-6));
}

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--hospital") == 0) {
    const double v = argc > 2 ? std::atof(argv[2]) : 0.3;
    const bool trace = argc > 3 && std::strcmp(argv[3], "--trace") == 0;
    print_hospital(hospital_flight(v, 0.7, trace), v, 0.7);
    return 0;
  }
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int seeds = quick ? 5 : 20;
  const double trot_s = quick ? 6 : 10;

  // 1. Trot at 0.5 m/s on flat ground: tracking, MPC times, real-time factor.
  MujocoBackend trot(vrpc::backends::test_map(false));
  trot.command({0.5, 0, 0});
  const Run t = run(trot, trot_s, [](double) {});
  const double vx_err = std::abs(t.vx_mean - 0.5) / 0.5;
  const double rate = t.mpc_cpu.size() / t.sim_s;
  const double rtf = t.sim_s / t.cpu_s;

  // 2. Walk up 5 steps of 10 cm at 0.3 m/s.
  MujocoOptions wo;
  wo.gait = GaitKind::kWalk;
  MujocoBackend walk(vrpc::backends::test_map(true, 5, 0.10), wo);
  walk.command({0.3, 0, 0});
  const Run w = run(walk, 20, [](double) {});

  // 3. Switches at speed: trot 0.5 m/s → walk (limited to 0.3 m/s) at 3 s → trot at 7 s, to 11 s.
  MujocoBackend sw(vrpc::backends::test_map(false));
  sw.command({0.5, 0, 0});
  const Run s = run(sw, 11, [&](double time) {
    if (time >= 3 && time < 3.02) sw.request_gait(GaitKind::kWalk);
    if (time >= 7 && time < 7.02) sw.request_gait(GaitKind::kTrot);
  });

  // 4. Pushes: trot 0.5 m/s for 8 s with 30 N × 0.1 s pushes about every 2 s, per seed.
  int falls = 0;
  double push_vx_err_max = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    MujocoOptions po;
    po.seed = seed;
    po.push_force = 30;
    MujocoBackend p(vrpc::backends::test_map(false), po);
    p.command({0.5, 0, 0});
    const Run r = run(p, 8, [](double) {});
    falls += r.fell;
    if (!r.fell) push_vx_err_max = std::max(push_vx_err_max, std::abs(r.vx_mean - 0.5) / 0.5);
  }

  // 5. The large hospital's flight at the walk's top speed from three starting points (the
  // footholds fall differently on the treads), and at 0.2 m/s.
  const double befores[] = {0.5, 0.7, 1.0};
  std::vector<Run> flights;
  for (double b : befores) flights.push_back(hospital_flight(0.3, b));
  const Run slow = hospital_flight(0.2, 0.7);

  std::printf("| measure | value | target | met |\n|---|---|---|---|\n");
  std::printf("| MPC solve CPU time, trot (median / p99 / max) | %.1f / %.1f / %.1f ms | — | — |\n",
              pct(t.mpc_cpu, 0.5), pct(t.mpc_cpu, 0.99), pct(t.mpc_cpu, 1.0));
  std::printf("| MPC solve wall time, trot (median / p99) | %.1f / %.1f ms | — | — |\n",
              pct(t.mpc_wall, 0.5), pct(t.mpc_wall, 0.99));
  std::printf("| MPC rate (solves per simulated second) | %.1f Hz | ≥ 50 Hz | %s |\n", rate,
              ok(rate >= 50));
  std::printf(
      "| real-time factor, controller + simulator, one core (CPU) | %.2f× (%.1f s sim in "
      "%.1f s CPU, %.1f s wall) | > 1 | %s |\n",
      rtf, t.sim_s, t.cpu_s, t.wall_s, ok(rtf > 1));
  std::printf("| trot 0.5 m/s: mean vx after 2 s, error | %.3f m/s, %.1f%% | < 10%% | %s |\n",
              t.vx_mean, 100 * vx_err, ok(!t.fell && vx_err < 0.10));
  std::printf(
      "| walk 0.3 m/s: 5 steps of 10 cm climbed in 20 s | %.2f m of 0.50 m%s | all | %s |\n",
      w.climbed, w.fell ? " (fell)" : "", ok(!w.fell && w.climbed >= 0.5 - 1e-6));
  std::printf("| walk 0.3 m/s on the stairs: mean vx, error | %.3f m/s, %.1f%% | — | — |\n",
              w.vx_mean, 100 * std::abs(w.vx_mean - 0.3) / 0.3);
  std::printf("| switches trot 0.5 → walk → trot at speed | %d switches, %s | no fall | %s |\n",
              s.switches, s.fell ? "fell" : "no fall", ok(!s.fell && s.switches == 2));
  std::printf(
      "| falls, trot 0.5 m/s 8 s, 30 N × 0.1 s pushes every ~2 s | %d of %d seeds | 0 | "
      "%s |\n",
      falls, seeds, ok(falls == 0));
  std::printf("| worst vx error among pushed runs | %.1f%% | — | — |\n", 100 * push_vx_err_max);
  for (int i = 0; i < 3; ++i) print_hospital(flights[i], 0.3, befores[i]);
  print_hospital(slow, 0.2, 0.7);
  return 0;
}
