#include "runtime/perception/drift.h"

namespace vrpc::perception {

void DriftClassifier::add(double time, const Eigen::Vector3d& position) {
  if (!samples_.empty() && time < samples_.back().time) samples_.clear();
  samples_.push_back({time, position});
  while (!samples_.empty() && samples_.front().time < time - config_.window) samples_.pop_front();
  recompute();
}

void DriftClassifier::recompute() {
  DriftState s;
  s.samples = static_cast<int>(samples_.size());
  if (samples_.empty()) {
    state_ = s;
    return;
  }
  double tm = 0;
  Eigen::Vector3d pm = Eigen::Vector3d::Zero();
  for (const Sample& x : samples_) tm += x.time, pm += x.position;
  tm /= s.samples;
  pm /= s.samples;
  double stt = 0;
  Eigen::Vector2d stp = Eigen::Vector2d::Zero();
  for (const Sample& x : samples_) {
    const double dt = x.time - tm;
    stt += dt * dt;
    stp += dt * (x.position - pm).head<2>();
  }
  if (stt > 1e-12) s.velocity = stp / stt;
  s.speed = s.velocity.norm();
  const double span = samples_.back().time - samples_.front().time;
  s.moving = s.samples >= config_.min_samples && span >= config_.min_span &&
             s.speed > config_.speed_threshold;
  s.position = pm;
  if (s.moving) s.position.head<2>() += s.velocity * (samples_.back().time - tm);
  state_ = s;
}

}  // namespace vrpc::perception
