#include "runtime/backends/kinematic_backend.h"

#include <algorithm>
#include <cmath>

#include "runtime/backends/scenario_loader.h"

namespace vrpc::backends {
namespace {

/// Clearance the base keeps when it stops at contact, metres: moves are
/// blocked within half of it, so that sliding along a contact or backing
/// away stays free despite the rounding of the collision checks.
constexpr double kContactGap = 1e-3;

double finite_or_zero(double v) {
  return std::isfinite(v) ? v : 0.0;
}

/// Distance from p to the footprint of a shape centred at c (negative inside).
double shape_distance(const Shape& sh, world::Point c, world::Point p) {
  if (sh.kind == Shape::kCylinder) return world::distance(p, c) - sh.radius;
  double cs = std::cos(sh.yaw), sn = std::sin(sh.yaw);
  world::Point rel = p - c;
  double lx = std::abs(cs * rel.x + sn * rel.y) - 0.5 * sh.size_x;
  double ly = std::abs(-sn * rel.x + cs * rel.y) - 0.5 * sh.size_y;
  if (lx <= 0 && ly <= 0) return std::max(lx, ly);
  return std::hypot(std::max(lx, 0.0), std::max(ly, 0.0));
}

}  // namespace

KinematicBackend::KinematicBackend(Scenario scenario)
    : scenario_(std::move(scenario)),
      world_(scenario_.map),
      sensors_(scenario_),
      pose_(scenario_.start) {}

std::unique_ptr<KinematicBackend> KinematicBackend::from_file(const std::string& path) {
  return std::make_unique<KinematicBackend>(load_scenario_or_throw(path));
}

void KinematicBackend::command(const VelocityCommand& cmd) {
  const RobotLimits& l = scenario_.limits;
  VelocityCommand c;
  c.vx = std::clamp(finite_or_zero(cmd.vx), -l.max_reverse_speed, l.max_speed);
  c.vy = std::clamp(finite_or_zero(cmd.vy), -l.max_lateral_speed, l.max_lateral_speed);
  double speed = std::hypot(c.vx, c.vy);
  if (speed > l.max_speed) c.vx *= l.max_speed / speed, c.vy *= l.max_speed / speed;
  c.yaw_rate = std::clamp(finite_or_zero(cmd.yaw_rate), -l.max_yaw_rate, l.max_yaw_rate);
  command_ = c;
}

double KinematicBackend::object_clearance(world::Point p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const SimInstance& si : scenario_.instances) {
    if (!si.solid || !si.present_at(time_)) continue;
    best = std::min(best, shape_distance(si.shape, si.position_at(time_), p));
  }
  return best;
}

bool KinematicBackend::touches_object(world::Point p) const {
  return object_clearance(p) <= world_.footprint_radius();
}

bool KinematicBackend::blocked_move(world::Point a, world::Point b, double margin) const {
  double r = world_.footprint_radius() + margin;
  const world::Box2& bounds = scenario_.map.bounds;
  if (b.x - r < bounds.min.x || b.x + r > bounds.max.x || b.y - r < bounds.min.y ||
      b.y + r > bounds.max.y)
    return true;
  if (a == b ? world_.collision().disk_collides(b, r)
             : world_.collision().capsule_collides(a, b, r))
    return true;
  for (const SimInstance& si : scenario_.instances) {
    if (!si.solid || !si.present_at(time_)) continue;
    world::Point c = si.position_at(time_);
    double db = shape_distance(si.shape, c, b);
    // Touching at b is blocking unless the move gets away from the object
    // (a person may walk into the standing robot).
    if (db <= r && db <= shape_distance(si.shape, c, a)) return true;
  }
  return false;
}

StepStatus KinematicBackend::step(double dt) {
  if (!(dt > 0)) return StepStatus::kOk;
  const RobotLimits& l = scenario_.limits;
  StepStatus status = StepStatus::kOk;
  int n = std::max(1, static_cast<int>(std::ceil(dt / 0.01 - 1e-9)));
  double h = dt / n;
  for (int i = 0; i < n; ++i) {
    // Velocity toward the command within the acceleration limits.
    VelocityCommand v0 = velocity_;
    double ax = command_.vx - v0.vx, ay = command_.vy - v0.vy;
    double a = std::hypot(ax, ay), amax = l.max_accel * h;
    if (a > amax) ax *= amax / a, ay *= amax / a;
    velocity_.vx = v0.vx + ax;
    velocity_.vy = v0.vy + ay;
    double aw =
        std::clamp(command_.yaw_rate - v0.yaw_rate, -l.max_yaw_accel * h, l.max_yaw_accel * h);
    velocity_.yaw_rate = v0.yaw_rate + aw;
    // Trapezoidal velocities, midpoint heading.
    double vx = 0.5 * (v0.vx + velocity_.vx), vy = 0.5 * (v0.vy + velocity_.vy);
    double w = 0.5 * (v0.yaw_rate + velocity_.yaw_rate);
    double yaw_mid = pose_.yaw + 0.5 * w * h;
    double c = std::cos(yaw_mid), s = std::sin(yaw_mid);
    world::Point from = pose_.position();
    world::Point to{from.x + (c * vx - s * vy) * h, from.y + (s * vx + c * vy) * h};
    time_ += h;  // objects where they are at the end of the sub-step
    if (!(to == from) &&
        (status == StepStatus::kBlocked || blocked_move(from, to, 0.5 * kContactGap))) {
      // Stop just short of contact: the largest fraction of the move that
      // keeps kContactGap of clearance (bisection). Once blocked, the rest
      // of the step only turns.
      double lo = 0, hi = 1;
      if (status == StepStatus::kBlocked) hi = 0;
      for (int it = 0; it < 24 && hi > 0; ++it) {
        double mid = 0.5 * (lo + hi);
        if (blocked_move(from, world::lerp(from, to, mid), kContactGap))
          hi = mid;
        else
          lo = mid;
      }
      to = lo > 0 ? world::lerp(from, to, lo) : from;
      velocity_.vx = velocity_.vy = 0;
      status = StepStatus::kBlocked;
    }
    pose_.x = to.x;
    pose_.y = to.y;
    pose_.yaw = std::remainder(pose_.yaw + w * h, 2 * M_PI);
  }
  return status;
}

CameraRender KinematicBackend::render_now() {
  return sensors_.render_now(pose_, time_);
}

std::optional<perception::Frame> KinematicBackend::capture() {
  return sensors_.capture(pose_, time_);
}

std::vector<TrueInstance> KinematicBackend::truth() const {
  return sensors_.truth(time_);
}

}  // namespace vrpc::backends
