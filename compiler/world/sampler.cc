#include "compiler/world/sampler.h"

#include <cmath>

namespace vrpc::world {

Point FreeSpaceSampler::uniform() {
  const Box2& b = world_->map().bounds;
  return {b.min.x + u01() * b.width(), b.min.y + u01() * b.height()};
}

std::optional<Point> FreeSpaceSampler::sample(int max_tries) {
  for (int i = 0; i < max_tries; ++i) {
    Point p = uniform();
    if (world_->is_free(p)) return p;
  }
  return std::nullopt;
}

std::optional<Point> FreeSpaceSampler::sample_in(const Polygon& poly, int max_tries) {
  if (poly.size() < 3) return std::nullopt;
  Box2 b = bounding_box(poly);
  for (int i = 0; i < max_tries; ++i) {
    Point p{b.min.x + u01() * b.width(), b.min.y + u01() * b.height()};
    if (contains(poly, p) && world_->is_free(p)) return p;
  }
  return std::nullopt;
}

std::optional<Point> FreeSpaceSampler::sample_near(Point c, double radius, int max_tries) {
  for (int i = 0; i < max_tries; ++i) {
    double r = radius * std::sqrt(u01()), a = 2 * M_PI * u01();
    Point p{c.x + r * std::cos(a), c.y + r * std::sin(a)};
    if (world_->is_free(p)) return p;
  }
  return std::nullopt;
}

}  // namespace vrpc::world
