#include "runtime/perception/tracker.h"

#include <algorithm>
#include <tuple>

namespace vrpc::perception {

Eigen::Vector3d Track::predicted(double time) const {
  const DriftState s = drift.state();
  Eigen::Vector3d p = s.samples > 0 ? s.position : position;
  if (s.moving) p.head<2>() += s.velocity * std::max(0.0, time - last_seen);
  return p;
}

const Track* Tracker::find(int id) const {
  for (const Track& t : tracks_)
    if (t.id == id) return &t;
  return nullptr;
}

std::vector<int> Tracker::update(double time, const std::vector<TrackMeasurement>& measurements) {
  std::vector<int> ids(measurements.size(), 0);
  std::vector<std::tuple<double, int, std::size_t, std::size_t>> pairs;  // dist, id, track, meas
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    const Eigen::Vector2d pred = tracks_[t].predicted(time).head<2>();
    for (std::size_t m = 0; m < measurements.size(); ++m) {
      if (measurements[m].object_class != tracks_[t].object_class) continue;
      const double d = (measurements[m].position.head<2>() - pred).norm();
      if (d <= config_.gate) pairs.emplace_back(d, tracks_[t].id, t, m);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> track_used(tracks_.size(), false);
  for (const auto& [d, id, t, m] : pairs) {
    if (track_used[t] || ids[m] != 0) continue;
    track_used[t] = true;
    ids[m] = id;
    Track& tr = tracks_[t];
    tr.position = measurements[m].position;
    tr.last_seen = time;
    ++tr.hits;
    tr.drift.add(time, tr.position);
  }
  for (std::size_t m = 0; m < measurements.size(); ++m) {
    if (ids[m] != 0) continue;
    Track tr;
    tr.id = next_id_++;
    tr.object_class = measurements[m].object_class;
    tr.position = measurements[m].position;
    tr.first_seen = tr.last_seen = time;
    tr.hits = 1;
    tr.drift = DriftClassifier(config_.drift);
    tr.drift.add(time, tr.position);
    ids[m] = tr.id;
    tracks_.push_back(std::move(tr));
  }
  std::erase_if(tracks_, [&](const Track& tr) { return time - tr.last_seen > config_.max_unseen; });
  return ids;
}

}  // namespace vrpc::perception
