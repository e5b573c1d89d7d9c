// FCL lives here and nowhere else in vrpc's public headers.
#include "compiler/world/collision.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace vrpc::world {
namespace {

/// Prisms reach from z = -kHalfHeight to +kHalfHeight around the query plane.
constexpr double kHalfHeight = 1.0;

using Object = fcl::CollisionObjectd;

/// A convex counterclockwise polygon extruded to a prism.
std::shared_ptr<fcl::Convexd> prism(const Polygon& poly) {
  const int k = static_cast<int>(poly.size());
  auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
  for (Point p : poly) verts->emplace_back(p.x, p.y, -kHalfHeight);
  for (Point p : poly) verts->emplace_back(p.x, p.y, kHalfHeight);
  auto faces = std::make_shared<std::vector<int>>();
  // Bottom (clockwise seen from above = outward normal -z), top, sides.
  faces->push_back(k);
  for (int i = k - 1; i >= 0; --i) faces->push_back(i);
  faces->push_back(k);
  for (int i = 0; i < k; ++i) faces->push_back(k + i);
  for (int i = 0; i < k; ++i) {
    int j = (i + 1) % k;
    faces->insert(faces->end(), {4, i, j, k + j, k + i});
  }
  return std::make_shared<fcl::Convexd>(verts, k + 2, faces);
}

/// Merges blocked cells into rectangles: runs along rows, stacked while the
/// same run repeats in the next row.
std::vector<Box2> grid_boxes(const OccupancyGrid& g) {
  std::vector<Box2> out;
  std::map<std::pair<int, int>, int> open;  // (c0, c1) -> first row
  auto close = [&](std::pair<int, int> run, int r0, int r1) {
    out.push_back({{g.origin.x + run.first * g.resolution, g.origin.y + r0 * g.resolution},
                   {g.origin.x + run.second * g.resolution, g.origin.y + r1 * g.resolution}});
  };
  for (int row = 0; row <= g.height; ++row) {
    std::map<std::pair<int, int>, int> next;
    if (row < g.height) {
      for (int c = 0; c < g.width;) {
        if (!g.blocked(c, row)) {
          ++c;
          continue;
        }
        int c0 = c;
        while (c < g.width && g.blocked(c, row)) ++c;
        std::pair<int, int> run{c0, c};
        auto it = open.find(run);
        next[run] = it != open.end() ? it->second : row;
        if (it != open.end()) open.erase(it);
      }
    }
    for (auto& [run, r0] : open) close(run, r0, row);
    open = std::move(next);
  }
  return out;
}

}  // namespace

struct CollisionChecker::Impl {
  std::vector<Polygon> pieces;
  std::vector<std::unique_ptr<Object>> objects;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager;

  bool collides(Object& query) const {
    if (objects.empty()) return false;
    fcl::DefaultCollisionData<double> data;
    manager->collide(&query, &data, fcl::DefaultCollisionFunction<double>);
    return data.result.isCollision();
  }
};

CollisionChecker::CollisionChecker(const Map& map) : impl_(std::make_unique<Impl>()) {
  for (const Wall& w : map.walls)
    for (Polygon& p : convex_partition(w.polygon)) impl_->pieces.push_back(std::move(p));
  for (const Obstacle& o : map.obstacles)
    for (Polygon& p : convex_partition(o.polygon)) impl_->pieces.push_back(std::move(p));
  if (map.occupancy)
    for (const Box2& b : grid_boxes(*map.occupancy))
      impl_->pieces.push_back({b.min, {b.max.x, b.min.y}, b.max, {b.min.x, b.max.y}});
  impl_->manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  for (const Polygon& p : impl_->pieces) {
    auto obj = std::make_unique<Object>(prism(p), fcl::Transform3d::Identity());
    obj->computeAABB();
    impl_->manager->registerObject(obj.get());
    impl_->objects.push_back(std::move(obj));
  }
  impl_->manager->setup();
}

CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

bool CollisionChecker::disk_collides(Point c, double r) const {
  // FCL wants a positive radius; a point query uses a tiny sphere.
  auto sphere = std::make_shared<fcl::Sphered>(std::max(r, 1e-9));
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = fcl::Vector3d(c.x, c.y, 0);
  Object query(sphere, tf);
  query.computeAABB();
  return impl_->collides(query);
}

bool CollisionChecker::capsule_collides(Point a, Point b, double r) const {
  double len = distance(a, b);
  if (len == 0) return disk_collides(a, r);
  auto capsule = std::make_shared<fcl::Capsuled>(std::max(r, 1e-9), len);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  Point m = lerp(a, b, 0.5);
  tf.translation() = fcl::Vector3d(m.x, m.y, 0);
  tf.linear() = fcl::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(),
                                                 fcl::Vector3d(b.x - a.x, b.y - a.y, 0))
                    .toRotationMatrix();
  Object query(capsule, tf);
  query.computeAABB();
  return impl_->collides(query);
}

double CollisionChecker::clearance(Point p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Polygon& poly : impl_->pieces) {
    if (contains(poly, p)) return 0;
    for (std::size_t i = 0, n = poly.size(); i < n; ++i)
      best = std::min(best, point_segment_distance(p, poly[i], poly[(i + 1) % n]));
  }
  return best;
}

const std::vector<Polygon>& CollisionChecker::pieces() const {
  return impl_->pieces;
}

std::size_t CollisionChecker::object_count() const {
  return impl_->objects.size();
}

}  // namespace vrpc::world
