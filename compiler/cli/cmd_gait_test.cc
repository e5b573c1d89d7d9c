// vrpc gait-test: the MuJoCo A1 walking alone, headless; prints velocity, heading and height
// tracking, MPC solve times, the real-time factor and whether it fell.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "compiler/cli/cli.h"
#include "runtime/backends/mujoco_backend.h"

namespace vrpc::cli {
namespace {

struct GaitTestOptions {
  std::string gait = "trot";
  double speed = 0.5;
  double yaw_rate = 0;
  std::string terrain = "flat";
  double duration = 10;
  double switch_at = -1;
  double push = 0;
  unsigned seed = 1;
  bool trace = false;
};

std::optional<control::GaitKind> parse_gait(const std::string& s) {
  if (s == "trot") return control::GaitKind::kTrot;
  if (s == "walk") return control::GaitKind::kWalk;
  return std::nullopt;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

int run_gait_test(const GaitTestOptions& o) {
  const auto gait = parse_gait(o.gait);
  if (!gait) {
    print_error("unknown gait '" + o.gait + "' (valid: trot, walk)");
    return kError;
  }
  if (o.terrain != "flat" && o.terrain != "stairs") {
    print_error("unknown terrain '" + o.terrain + "' (valid: flat, stairs)");
    return kError;
  }
  if (!(o.duration > 0 && o.duration <= 3600)) {
    print_error("bad duration " + std::to_string(o.duration) + " (valid: 0 < S <= 3600 seconds)");
    return kError;
  }
  if (!(std::abs(o.speed) <= 1.0)) {
    print_error("bad speed " + std::to_string(o.speed) + " (valid: -1 <= V <= 1 m/s)");
    return kError;
  }
  if (o.switch_at >= 0 && !(o.switch_at < o.duration)) {
    print_error("bad --switch-at " + std::to_string(o.switch_at) + " (valid: 0 <= T < duration)");
    return kError;
  }
  if (o.push < 0) {
    print_error("bad push " + std::to_string(o.push) + " (valid: >= 0 N)");
    return kError;
  }
  const bool stairs = o.terrain == "stairs";
  backends::MujocoOptions mo;
  mo.gait = *gait;
  mo.push_force = o.push;
  mo.seed = o.seed;
  backends::MujocoBackend sim(backends::test_map(stairs), mo);
  sim.command({o.speed, 0, o.yaw_rate});

  const double frame = 0.02;
  const double settle = std::min(2.0, o.duration / 2);  // ramp-up excluded from the errors
  double cmd_sum = 0, vx_sum = 0, height_err_sum = 0, yaw_err_max = 0, height_err_max = 0;
  int samples = 0;
  bool switched = false;
  const auto wall0 = std::chrono::steady_clock::now();
  backends::StepStatus st = backends::StepStatus::kOk;
  const double yaw0 = sim.body().rpy.z();
  while (sim.time() < o.duration - 1e-9) {
    if (o.switch_at >= 0 && !switched && sim.time() >= o.switch_at) {
      sim.request_gait(*gait == control::GaitKind::kTrot ? control::GaitKind::kWalk
                                                         : control::GaitKind::kTrot);
      switched = true;
    }
    st = sim.step(frame);
    if (st == backends::StepStatus::kFallen) break;
    const backends::BodyState b = sim.body();
    if (o.trace && std::lround(sim.time() / frame) % 5 == 0)
      std::printf("t %.2f x %.3f z %.3f h %.3f vx %.3f vy %.3f rpy %.3f %.3f %.3f gait %s\n",
                  sim.time(), b.pos.x(), b.pos.z(), b.height, b.vx, b.vy, b.rpy.x(), b.rpy.y(),
                  b.rpy.z(), control::to_string(sim.gait()).c_str());
    const double yaw_ref = yaw0 + o.yaw_rate * sim.time();
    yaw_err_max = std::max(yaw_err_max, std::abs(std::remainder(b.rpy.z() - yaw_ref, 2 * M_PI)));
    if (sim.time() >= settle) {
      vx_sum += b.vx;
      cmd_sum += sim.controller().command().x();
      const double he = std::abs(b.height - mo.controller.height);
      height_err_sum += he;
      height_err_max = std::max(height_err_max, he);
      ++samples;
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const backends::BodyState b = sim.body();
  const auto& stats = sim.controller().stats();
  const double vx_mean = samples ? vx_sum / samples : 0;
  // The controller's own command: the request, limited (walk: 0.3 m/s) and ramped.
  const double cmd_mean = samples ? cmd_sum / samples : 0;
  const double cpu = sim.controller_cpu_s() + sim.simulator_cpu_s();

  std::printf("gait-test: %s, %.2f m/s, %s, %.1f s", o.gait.c_str(), o.speed, o.terrain.c_str(),
              o.duration);
  if (o.switch_at >= 0) std::printf(", switch at %.1f s", o.switch_at);
  std::printf("\n");
  if (samples) {
    std::printf("  vx: commanded %.3f m/s (mean in force %.3f), mean %.3f m/s after %.1f s",
                o.speed, cmd_mean, vx_mean, settle);
    if (cmd_mean != 0)
      std::printf(", error %.1f%%\n", 100 * std::abs(vx_mean - cmd_mean) / std::abs(cmd_mean));
    else
      std::printf(", error %.3f m/s\n", std::abs(vx_mean));
    std::printf("  height: target %.3f m, mean |error| %.4f m, max %.4f m\n", mo.controller.height,
                height_err_sum / samples, height_err_max);
  }
  std::printf("  yaw: max |error| %.3f rad\n", yaw_err_max);
  std::printf(
      "  MPC: %zu solves (%.1f Hz of sim time), median %.2f ms, p99 %.2f ms, max %.2f ms, "
      "failures %d\n",
      stats.mpc_ms.size(), sim.time() > 0 ? stats.mpc_ms.size() / sim.time() : 0.0,
      percentile(stats.mpc_ms, 0.5), percentile(stats.mpc_ms, 0.99), percentile(stats.mpc_ms, 1.0),
      stats.mpc_failures);
  std::printf(
      "  real-time factor: %.2f (CPU: controller %.2f s + simulator %.2f s for %.2f s); "
      "wall %.2f s\n",
      cpu > 0 ? sim.time() / cpu : 0.0, sim.controller_cpu_s(), sim.simulator_cpu_s(), sim.time(),
      wall);
  std::printf("  travelled: %.2f m forward, climbed %.2f m; gait now %s, %d switch(es)\n",
              b.pos.x(), sim.scene().ground_height(b.pos.x(), b.pos.y()) - sim.scene().start_ground,
              control::to_string(sim.gait()).c_str(), stats.gait_switches);
  if (st == backends::StepStatus::kFallen) {
    std::printf("  result: FELL at t = %.2f s\n", sim.time());
    return kNegative;
  }
  std::printf("  result: walked (no fall)\n");
  return kOk;
}

}  // namespace

Action register_gait_test(CLI::App& app, const GlobalOptions&) {
  auto opts = std::make_shared<GaitTestOptions>();
  CLI::App* sub = &app;
  sub->add_option("--gait", opts->gait, "trot | walk (default trot)");
  sub->add_option("--speed", opts->speed, "forward velocity command, m/s (default 0.5)");
  sub->add_option("--yaw-rate", opts->yaw_rate, "yaw rate command, rad/s (default 0)");
  sub->add_option("--terrain", opts->terrain, "flat | stairs (5 steps of 10 cm, 1.5 m ahead)");
  sub->add_option("--duration", opts->duration, "simulated seconds (default 10)");
  sub->add_option("--switch-at", opts->switch_at, "switch to the other gait at T seconds");
  sub->add_option("--push", opts->push, "random horizontal pushes of this force, N (default 0)");
  sub->add_option("--seed", opts->seed, "seed of the pushes (default 1)");
  sub->add_flag("--trace", opts->trace, "print the trunk's state every 0.1 s");
  return [opts] { return run_gait_test(*opts); };
}

}  // namespace vrpc::cli
