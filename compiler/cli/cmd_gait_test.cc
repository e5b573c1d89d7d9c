// vrpc gait-test: the MuJoCo A1 walking alone, headless; prints velocity, heading and height
// tracking, MPC solve times, the real-time factor and whether it fell.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <filesystem>
#include <memory>

#include "compiler/cli/cli.h"
#include "runtime/backends/mujoco_backend.h"
#include "runtime/backends/mujoco_camera.h"
#include "runtime/perception/image_file.h"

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
  std::string record;     // directory of PNG frames; empty: none
  double record_fps = 25;  // frames per simulated second
};

/// A chase camera 1.6 m behind and 0.8 m above the trunk, looking at it.
Eigen::Isometry3d chase_camera(const backends::BodyState& b) {
  const double yaw = b.rpy.z();
  const Eigen::Vector3d target = b.pos;
  const Eigen::Vector3d eye = target + Eigen::Vector3d(-1.6 * std::cos(yaw) + 0.6 * std::sin(yaw),
                                                       -1.6 * std::sin(yaw) - 0.6 * std::cos(yaw),
                                                       0.8);
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = eye;
  return pose;
}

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
  if (!o.record.empty() && !(o.record_fps > 0 && o.record_fps <= 100)) {
    print_error("bad --record-fps " + std::to_string(o.record_fps) + " (valid: 0 < F <= 100)");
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
  // Frames for a video: the robot seen from behind, rendered offscreen (OSMesa).
  std::unique_ptr<backends::MujocoCamera> recorder;
  long recorded = 0;
  if (!o.record.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.record, ec);
    if (ec) {
      print_error("cannot create '" + o.record + "': " + ec.message());
      return kError;
    }
    perception::CameraIntrinsics in;
    in.width = 640, in.height = 480, in.fx = in.fy = 554, in.cx = 320, in.cy = 240;
    in.max_range = 50;
    recorder = std::make_unique<backends::MujocoCamera>(sim.mj_model(), in);
  }
  auto record_frame = [&] {
    if (!recorder || sim.time() + 1e-9 < recorded / o.record_fps) return;
    const backends::MujocoRender r = recorder->render(sim.mj_data(), chase_camera(sim.body()));
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05ld.png", recorded++);
    perception::write_png((std::filesystem::path(o.record) / name).string(), r.frame.rgb, 640, 480);
  };
  record_frame();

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
    try {
      record_frame();
    } catch (const std::exception& e) {
      print_error(e.what());
      return kError;
    }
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
  if (recorder)
    std::printf("  recorded: %ld frames (%.0f a second) in %s\n", recorded, o.record_fps,
                o.record.c_str());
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
  sub->add_option("--record", opts->record,
                  "write PNG frames (640x480, chase camera) to this directory, for a video");
  sub->add_option("--record-fps", opts->record_fps, "frames per simulated second (default 25)");
  return [opts] { return run_gait_test(*opts); };
}

}  // namespace vrpc::cli
