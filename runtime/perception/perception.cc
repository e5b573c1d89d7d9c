#include "runtime/perception/perception.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "runtime/perception/cluster_summary.h"
#include "runtime/perception/perception_params.h"

namespace vrpc::perception {
namespace {

using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

/// The median optical depth of world points seen from `camera` (world position).
double median_range(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& camera) {
  std::vector<double> r;
  r.reserve(pts.size());
  for (const auto& p : pts) r.push_back((p - camera).norm());
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return r[r.size() / 2];
}

}  // namespace

Perception::Perception(const PerceptionConfig& config, std::vector<PriorInstance> priors)
    : config_((validate(config), config)),
      tracker_(config.tracker),
      world_(std::move(priors), config.world) {}

bool Perception::is_person(const std::string& object_class) const {
  return std::find(config_.person_classes.begin(), config_.person_classes.end(), object_class) !=
         config_.person_classes.end();
}

namespace {

/// The cluster the box is about: of the clusters with at least `min_points` points, the one
/// with the most points in the box's central window (the middle third across, the middle half
/// down), ties to the larger cluster. A thin object's box also holds the wall behind it, whose
/// cluster can be the largest; the object fills the box's centre. With `nearest`, of the
/// clusters with at least a quarter of the best one's central points, the nearest to the
/// camera: a loose box off-centre on a bottle may hold more wall than bottle in its centre, but
/// what a box is about stands in front of its background. −1 when no cluster is large enough.
int central_cluster(const Frame& frame, const DetectionBox& box,
                    const std::vector<Eigen::Vector3d>& points, const Clustering& cl,
                    int min_points, bool nearest) {
  const double w = box.x1 - box.x0, h = box.y1 - box.y0;
  const double u0 = box.x0 + w / 3, u1 = box.x1 - w / 3, v0 = box.y0 + h / 4, v1 = box.y1 - h / 4;
  const Eigen::Isometry3d camera_from_world = frame.world_from_camera.inverse();
  const CameraIntrinsics& k = frame.intrinsics;
  std::vector<int> central(cl.sizes.size(), 0);
  std::vector<double> depth_sum(cl.sizes.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int c = cl.labels[i];
    if (c < 0) continue;
    const Eigen::Vector3d q = camera_from_world * points[i];
    if (q.z() <= 0) continue;
    depth_sum[c] += q.z();
    const double u = k.fx * q.x() / q.z() + k.cx, v = k.fy * q.y() / q.z() + k.cy;
    if (u >= u0 && u <= u1 && v >= v0 && v <= v1) ++central[c];
  }
  int best = -1;
  for (int c = 0; c < cl.cluster_count(); ++c) {
    if (cl.sizes[c] < min_points) continue;
    if (best < 0 || central[c] > central[best] ||
        (central[c] == central[best] && cl.sizes[c] > cl.sizes[best]))
      best = c;
  }
  if (!nearest || best < 0 || central[best] == 0) return best;
  auto depth = [&](int c) { return depth_sum[c] / cl.sizes[c]; };
  int front = best;
  for (int c = 0; c < cl.cluster_count(); ++c)
    if (cl.sizes[c] >= min_points && 4 * central[c] >= central[best] && depth(c) < depth(front))
      front = c;
  return front;
}

}  // namespace

PerceptionResult Perception::process(const Frame& frame) {
  const auto t_start = Clock::now();
  const CameraIntrinsics& k = frame.intrinsics;
  if (k.width <= 0 || k.height <= 0 || !(k.fx > 0) || !(k.fy > 0) ||
      frame.depth.size() != static_cast<std::size_t>(k.width) * k.height)
    throw std::invalid_argument("perception: frame at t=" + std::to_string(frame.time) + " has " +
                                std::to_string(frame.depth.size()) + " depth values for a " +
                                std::to_string(k.width) + "x" + std::to_string(k.height) +
                                " image (fx " + std::to_string(k.fx) + ", fy " +
                                std::to_string(k.fy) + "); expected width*height values and " +
                                "positive sizes and focal lengths");
  PerceptionResult out;
  StageTimings& tm = out.timings;
  const Eigen::Vector3d camera = frame.world_from_camera.translation();
  std::vector<Observation> obs;
  for (std::size_t b = 0; b < frame.boxes.size(); ++b) {
    const DetectionBox& box = frame.boxes[b];
    if (box.score < config_.min_score) continue;
    auto t0 = Clock::now();
    const BoxPoints bp = lift_box(frame, box, config_.lifting);
    tm.lift_us += us_since(t0);
    if (static_cast<int>(bp.points.size()) < config_.min_points) continue;

    t0 = Clock::now();
    DbscanConfig dc = config_.dbscan;
    const double spacing = bp.stride * median_range(bp.points, camera) / frame.intrinsics.fx;
    dc.eps = std::max(dc.eps, config_.eps_pixel_spacings * spacing);
    const Clustering cl = dbscan(bp.points, dc);
    tm.cluster_us += us_since(t0);
    const int largest = central_cluster(frame, box, bp.points, cl, config_.min_points,
                                        !is_person(box.object_class));
    if (largest < 0) continue;

    t0 = Clock::now();
    const ClusterSummary s = summarize_cluster(bp.points, cl.labels, largest, true);
    tm.hull_us += us_since(t0);

    Observation o;
    o.object_class = box.object_class;
    o.box_index = static_cast<int>(b);
    o.size = s.extent();
    o.hull_area = s.hull.area;
    o.score = box.score;
    o.point_count = s.point_count;
    o.box_points = static_cast<int>(bp.points.size());
    o.raw_position = s.centroid;
    o.person = is_person(box.object_class);
    if (o.person) {
      t0 = Clock::now();
      const CylinderFit fit = fit_cylinder(bp.points, s.centroid.head<2>(), config_.cylinder,
                                           Eigen::Vector2d(camera.head<2>()));
      tm.cylinder_us += us_since(t0);
      o.raw_position.head<2>() = fit.centre;
      o.frac = fit.frac();
    }
    obs.push_back(std::move(o));
  }

  auto t0 = Clock::now();
  // One object in two boxes: keep the observation with more points.
  std::vector<bool> drop(obs.size(), false);
  for (std::size_t i = 0; i < obs.size(); ++i)
    for (std::size_t j = i + 1; j < obs.size(); ++j) {
      if (drop[i] || drop[j] || obs[i].object_class != obs[j].object_class) continue;
      if ((obs[i].raw_position - obs[j].raw_position).head<2>().norm() >= config_.merge_distance)
        continue;
      drop[obs[i].point_count >= obs[j].point_count ? j : i] = true;
    }
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (!drop[i]) out.observations.push_back(std::move(obs[i]));
  std::vector<TrackMeasurement> ms;
  ms.reserve(out.observations.size());
  for (const Observation& o : out.observations) ms.push_back({o.object_class, o.raw_position});
  const std::vector<int> ids = tracker_.update(frame.time, ms);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    Observation& o = out.observations[i];
    o.track_id = ids[i];
    const Track* tr = tracker_.find(ids[i]);
    if (!tr) continue;  // only when max_unseen < 0
    const DriftState d = tr->drift.state();
    o.track_hits = tr->hits;
    o.position = d.position;
    o.moving = d.moving;
    o.velocity = d.velocity;
  }
  tm.track_us = us_since(t0);

  t0 = Clock::now();
  out.changes = world_.update(frame, out.observations);
  for (Observation& o : out.observations)
    if (const Instance* in = world_.instance_of_track(o.track_id)) o.instance_id = in->info.id;
  tm.world_us = us_since(t0);
  tm.total_us = us_since(t_start);
  return out;
}

}  // namespace vrpc::perception
