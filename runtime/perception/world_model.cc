#include "runtime/perception/world_model.h"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "runtime/perception/pinhole.h"

namespace vrpc::perception {

const char* to_string(ChangeKind kind) {
  switch (kind) {
    case ChangeKind::kNew:
      return "new";
    case ChangeKind::kMoved:
      return "moved";
    case ChangeKind::kMissing:
      return "missing";
    case ChangeKind::kRefound:
      return "refound";
  }
  return "?";
}

WorldModel::WorldModel(std::vector<PriorInstance> priors, const WorldModelConfig& config)
    : config_(config) {
  std::set<std::string> ids;
  for (PriorInstance& p : priors) {
    if (p.id.empty()) throw std::invalid_argument("world model: a prior instance has an empty id");
    if (!ids.insert(p.id).second)
      throw std::invalid_argument("world model: duplicate instance id '" + p.id + "'");
    Instance in;
    in.reported = p.position;
    in.info = std::move(p);
    instances_.push_back(std::move(in));
  }
}

const Instance* WorldModel::find(const std::string& id) const {
  for (const Instance& in : instances_)
    if (in.info.id == id) return &in;
  return nullptr;
}

const Instance* WorldModel::instance_of_track(int track_id) const {
  const auto it = track_to_instance_.find(track_id);
  return it == track_to_instance_.end() ? nullptr : &instances_[it->second];
}

bool WorldModel::expected_visible(const Frame& frame, const PriorInstance& instance) const {
  const CameraIntrinsics& k = frame.intrinsics;
  if (instance.extent > 0)
    for (double f : {0.25, 0.75}) {
      const Eigen::Vector3d q(instance.position.x(), instance.position.y(), f * instance.extent);
      const auto pq = project(frame, q);
      if (!pq || !in_image(k, pq->pixel, config_.image_margin)) return false;
    }
  const Eigen::Vector3d p(instance.position.x(), instance.position.y(), instance.height);
  const auto proj = project(frame, p);
  if (!proj) return false;
  if (!in_image(k, proj->pixel, config_.image_margin)) return false;
  if (proj->depth < k.min_range || proj->depth > config_.max_check_range) return false;
  const int u = static_cast<int>(std::floor(proj->pixel.x()));
  const int v = static_cast<int>(std::floor(proj->pixel.y()));
  const double d = frame.depth_at(u, v);
  if (valid_depth(k, d) && d < proj->depth - config_.occlusion_margin) return false;  // occluded
  return true;
}

std::string WorldModel::fresh_id(const std::string& object_class) const {
  int n = 1;
  for (const Instance& in : instances_)
    if (in.info.object_class == object_class) ++n;
  for (;; ++n) {
    const std::string id = object_class + "#" + std::to_string(n);
    if (!find(id)) return id;
  }
}

int WorldModel::bind(const Observation& o, double time) {
  const Eigen::Vector2d pos = o.position.head<2>();
  auto held = [&](const Instance& in) {
    return in.track_id != 0 && in.track_id != o.track_id && in.last_seen >= 0 &&
           time - in.last_seen < config_.binding_timeout;
  };
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < instances_.size(); ++i) {
    const Instance& in = instances_[i];
    if (in.info.object_class != o.object_class || held(in)) continue;
    const double d = (in.info.position - pos).norm();
    if (d <= in.info.radius && d < best_d) best = static_cast<int>(i), best_d = d;
  }
  if (best < 0 && o.track_hits < config_.confirm_hits) return -1;
  // A confirmed track far from every instance of its class: a movable one
  // that went missing has moved here; failing that (relocate_movables), any
  // movable one no other track holds.
  for (const bool missing_only : {true, false}) {
    if (best >= 0 || (!missing_only && !config_.relocate_movables)) break;
    for (std::size_t i = 0; i < instances_.size(); ++i) {
      const Instance& in = instances_[i];
      if (in.info.object_class != o.object_class || !in.info.movable || held(in)) continue;
      if (missing_only && !in.missing) continue;
      const double d = (in.info.position - pos).norm();
      if (d < best_d) best = static_cast<int>(i), best_d = d;
    }
  }
  if (best >= 0) {
    track_to_instance_[o.track_id] = best;
    return best;
  }
  return -1;
}

std::vector<WorldChange> WorldModel::update(const Frame& frame,
                                            const std::vector<Observation>& observations) {
  std::vector<WorldChange> changes;
  const double t = frame.time;
  std::vector<bool> seen(instances_.size(), false);
  const Eigen::Vector2d camera = frame.world_from_camera.translation().head<2>();
  // How much a sighting at `pos` says about a fixed object's place: boxes are looser and depth
  // coarser far away, and a thin object's box holds more background.
  auto sighting_weight = [&](const Eigen::Vector2d& pos) {
    const double r = std::max(0.5, (pos - camera).norm());
    return 1.0 / (r * r);
  };
  auto report = [&](ChangeKind kind, const Instance& in, int track) {
    changes.push_back({kind, in.info.id, in.info.object_class, in.info.position, track, t});
  };
  for (const Observation& o : observations) {
    const Eigen::Vector2d pos = o.position.head<2>();
    int idx = -1;
    if (auto it = track_to_instance_.find(o.track_id); it != track_to_instance_.end())
      idx = it->second;
    else
      idx = bind(o, t);
    if (idx < 0 && o.track_hits >= config_.confirm_hits) {
      Instance in;
      in.info.id = fresh_id(o.object_class);
      in.info.object_class = o.object_class;
      in.info.position = pos;
      in.info.radius = config_.new_radius;
      in.info.movable = o.person;
      in.estimate_weight = sighting_weight(pos);
      in.info.height = o.position.z();
      if (o.person) in.info.extent = config_.person_extent;
      in.from_prior = false;
      in.reported = pos;
      in.track_id = o.track_id;
      in.last_seen = t;
      instances_.push_back(std::move(in));
      seen.push_back(true);
      idx = static_cast<int>(instances_.size()) - 1;
      track_to_instance_[o.track_id] = idx;
      report(ChangeKind::kNew, instances_[idx], o.track_id);
      continue;
    }
    if (idx < 0) continue;
    Instance& in = instances_[idx];
    seen[idx] = true;
    in.last_seen = t;
    in.track_id = o.track_id;
    in.unseen_frames = 0;
    const bool far = (pos - in.info.position).norm() > config_.move_threshold;
    if (in.missing) {
      in.missing = false;
      if (in.info.movable) in.info.position = pos;
      in.reported = in.info.position;
      report(in.info.movable && far ? ChangeKind::kMoved : ChangeKind::kRefound, in, o.track_id);
      continue;
    }
    if (in.info.movable) {
      in.info.position = pos;
      if ((pos - in.reported).norm() > config_.move_threshold) {
        in.reported = pos;
        report(ChangeKind::kMoved, in, o.track_id);
      }
    } else if (!in.from_prior) {
      // A fixed object perception found was placed by its first confirmed sightings, maybe from
      // afar through a loose box; nearer ones refine it (older sightings fade, so the robot's
      // own approach decides). Map instances keep the map's position.
      const Eigen::Vector2d raw = o.raw_position.head<2>();  // this frame's, not the track's
      const double w = sighting_weight(raw);
      in.estimate_weight *= 0.9;
      in.info.position =
          (in.estimate_weight * in.info.position + w * raw) / (in.estimate_weight + w);
      in.estimate_weight += w;
    }
  }
  for (std::size_t i = 0; i < instances_.size(); ++i) {
    Instance& in = instances_[i];
    if (seen[i] || in.missing) continue;
    bool class_nearby = false;
    for (const Observation& o : observations)
      if (o.object_class == in.info.object_class &&
          (o.position.head<2>() - in.info.position).norm() <= in.info.radius)
        class_nearby = true;
    if (class_nearby || !expected_visible(frame, in.info)) {
      in.unseen_frames = 0;
      continue;
    }
    if (++in.unseen_frames >= config_.missing_after) {
      in.missing = true;
      report(ChangeKind::kMissing, in, 0);
    }
  }
  return changes;
}

}  // namespace vrpc::perception
