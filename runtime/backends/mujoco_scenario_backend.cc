#include "runtime/backends/mujoco_scenario_backend.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "runtime/backends/dataset_generator.h"
#include "runtime/perception/yolo_detector.h"

namespace vrpc::backends {
namespace {

std::string body_name(std::size_t i) { return "instance_" + std::to_string(i); }

MujocoOptions with_objects(MujocoOptions o, const Scenario& s) {
  for (std::size_t i = 0; i < s.instances.size(); ++i) {
    const SimInstance& si = s.instances[i];
    o.scene.objects.push_back({body_name(i), si.object_class, si.shape, si.colour});
  }
  return o;
}

}  // namespace

MujocoScenarioBackend::MujocoScenarioBackend(Scenario scenario,
                                             const MujocoScenarioOptions& options)
    : scenario_(std::move(scenario)),
      options_(options),
      legs_(std::make_unique<MujocoBackend>(
          scenario_.map, options.camera == CameraSource::kRendered
                             ? with_objects(options.legs, scenario_)
                             : options.legs)),
      sensors_(scenario_),
      rng_(scenario_.seed) {
  if (options_.camera != CameraSource::kRendered) return;
  const mjModel* m = legs_->mj_model();
  body_instance_.assign(m->nbody, -1);
  for (std::size_t i = 0; i < scenario_.instances.size(); ++i) {
    const int b = mj_name2id(m, mjOBJ_BODY, body_name(i).c_str());
    instance_body_.push_back(b);
    if (b >= 0) body_instance_[b] = static_cast<int>(i);
  }
  trunk_body_ = mj_name2id(m, mjOBJ_BODY, "trunk");
  camera_ = std::make_unique<MujocoCamera>(m, intrinsics_of(scenario_.camera), trunk_body_);
  if (options_.detector == DetectorSource::kYolo) {
    perception::YoloDetectorConfig yc;
    yc.confidence_threshold = options_.detector_confidence;
    yolo_ = std::make_unique<perception::YoloDetector>(
        options_.model_dir.empty() ? default_detector_model_dir() : options_.model_dir, yc);
  }
  place_objects();
}

MujocoScenarioBackend::~MujocoScenarioBackend() = default;

std::string default_detector_model_dir() { return VRPC_DETECTOR_MODEL_DIR; }

void MujocoScenarioBackend::command(const VelocityCommand& cmd) {
  const RobotLimits& l = scenario_.limits;
  VelocityCommand c;
  c.vx = std::clamp(std::isfinite(cmd.vx) ? cmd.vx : 0.0, -l.max_reverse_speed, l.max_speed);
  c.vy =
      std::clamp(std::isfinite(cmd.vy) ? cmd.vy : 0.0, -l.max_lateral_speed, l.max_lateral_speed);
  c.yaw_rate =
      std::clamp(std::isfinite(cmd.yaw_rate) ? cmd.yaw_rate : 0.0, -l.max_yaw_rate, l.max_yaw_rate);
  target_ = c;
}

StepStatus MujocoScenarioBackend::step(double dt) {
  auto toward = [](double from, double to, double max_delta) {
    return from + std::clamp(to - from, -max_delta, max_delta);
  };
  applied_.vx = toward(applied_.vx, target_.vx, accel_ * dt);
  applied_.vy = toward(applied_.vy, target_.vy, accel_ * dt);
  applied_.yaw_rate = toward(applied_.yaw_rate, target_.yaw_rate, yaw_accel_ * dt);
  legs_->command(applied_);
  const StepStatus st = legs_->step(dt);
  place_objects();
  return st;
}

void MujocoScenarioBackend::place_objects() {
  if (!camera_) return;
  const mjModel* m = legs_->mj_model();
  mjData* d = legs_->mj_data_mutable();
  const double t = legs_->time();
  for (std::size_t i = 0; i < scenario_.instances.size(); ++i) {
    const int b = instance_body_[i];
    if (b < 0) continue;
    const int k = m->body_mocapid[b];
    const SimInstance& si = scenario_.instances[i];
    double* pos = d->mocap_pos + 3 * k;
    if (!si.present_at(t)) {
      pos[2] = kHiddenObjectZ;
      continue;
    }
    const world::Point p = si.position_at(t);
    // People face where they walk (a little ahead on their route).
    double yaw = si.shape.yaw;
    if (si.route) {
      const world::Point q = si.position_at(t + 0.2);
      if (std::hypot(q.x - p.x, q.y - p.y) > 1e-3) yaw = std::atan2(q.y - p.y, q.x - p.x);
    }
    pos[0] = p.x, pos[1] = p.y, pos[2] = legs_->scene().ground_height(p.x, p.y);
    double* quat = d->mocap_quat + 4 * k;
    quat[0] = std::cos(yaw / 2), quat[1] = quat[2] = 0, quat[3] = std::sin(yaw / 2);
  }
}

Eigen::Isometry3d MujocoScenarioBackend::camera_pose() const {
  const mjData* d = legs_->mj_data();
  const int trunk = trunk_body_;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(d->xpos[3 * trunk], d->xpos[3 * trunk + 1],
                                       d->xpos[3 * trunk + 2]);
  base.linear() = Eigen::Quaterniond(d->xquat[4 * trunk], d->xquat[4 * trunk + 1],
                                     d->xquat[4 * trunk + 2], d->xquat[4 * trunk + 3])
                      .toRotationMatrix();
  return camera_on_base(base, scenario_.camera.forward, options_.camera_up,
                        scenario_.camera.pitch_deg * M_PI / 180);
}

MujocoRender MujocoScenarioBackend::render_now(bool segmentation) {
  if (!camera_) throw std::logic_error("render_now: the camera is not rendered");
  // The objects' bodies where place_objects() put them (the simulator's own step computes
  // positions before it moves them).
  mj_kinematics(legs_->mj_model(), legs_->mj_data_mutable());
  MujocoRender r = camera_->render(legs_->mj_data(), camera_pose(), segmentation);
  r.frame.time = time();
  return r;
}

std::optional<perception::Frame> MujocoScenarioBackend::capture() {
  if (!camera_) return sensors_.capture(legs_->pose(), legs_->time());
  const double t = time();
  if (t + 1e-9 < next_frame_ / scenario_.camera.rate) return std::nullopt;
  next_frame_ = static_cast<long>(std::floor(t * scenario_.camera.rate + 1e-9)) + 1;
  const bool seg = options_.detector == DetectorSource::kSegmentation;
  const auto t0 = std::chrono::steady_clock::now();
  MujocoRender r = render_now(seg);
  const auto t1 = std::chrono::steady_clock::now();
  perception::Frame& f = r.frame;
  if (yolo_) {
    f.boxes = yolo_->detect(f.rgb, f.intrinsics.width, f.intrinsics.height);
  } else {
    // Segmentation boxes labelled by instance index (body_instance_), then named by its class.
    for (const LabelledBox& lb : boxes_from_segmentation(r.body, f.intrinsics.width,
                                                         f.intrinsics.height, body_instance_,
                                                         DatasetOptions{})) {
      perception::DetectionBox box;
      box.object_class = scenario_.instances[lb.class_index].object_class;
      box.score = 1.0;
      box.x0 = lb.x0, box.y0 = lb.y0, box.x1 = lb.x1, box.y1 = lb.y1;
      f.boxes.push_back(std::move(box));
    }
  }
  const auto t2 = std::chrono::steady_clock::now();
  render_s_ += std::chrono::duration<double>(t1 - t0).count();
  detect_s_ += std::chrono::duration<double>(t2 - t1).count();
  ++frames_;
  // The depth camera's noise (the render is exact).
  if (scenario_.camera.depth_noise > 0) {
    std::normal_distribution<float> noise(0, static_cast<float>(scenario_.camera.depth_noise));
    for (float& z : f.depth)
      if (z > 0) z = std::max(0.0f, z + noise(rng_));
  }
  return std::move(f);
}

}  // namespace vrpc::backends
