#include "compiler/world/map.h"

namespace vrpc::world {

std::vector<Box2> OccupancyGrid::blocked_rectangles() const {
  struct Rect {
    int c0, c1, r0, r1;
  };
  std::vector<Rect> done, open;
  for (int r = 0; r <= height; ++r) {
    std::vector<Rect> next;
    int c = 0;
    while (r < height && c < width) {
      if (!blocked(c, r)) {
        ++c;
        continue;
      }
      const int c0 = c;
      while (c < width && blocked(c, r)) ++c;
      next.push_back({c0, c, r, r + 1});
    }
    for (const Rect& o : open) {
      bool extended = false;
      for (Rect& n : next)
        if (n.c0 == o.c0 && n.c1 == o.c1 && n.r0 == r) {
          n.r0 = o.r0;
          extended = true;
        }
      if (!extended) done.push_back(o);
    }
    open = std::move(next);
  }
  std::vector<Box2> out;
  out.reserve(done.size());
  for (const Rect& q : done)
    out.push_back({{origin.x + q.c0 * resolution, origin.y + q.r0 * resolution},
                   {origin.x + q.c1 * resolution, origin.y + q.r1 * resolution}});
  return out;
}

const Region* Map::find_region(const std::string& name) const {
  for (const Region& r : regions)
    if (r.name == name) return &r;
  return nullptr;
}

const ObjectInstance* Map::find_object(const std::string& id) const {
  for (const ObjectInstance& o : objects)
    if (o.id == id) return &o;
  return nullptr;
}

}  // namespace vrpc::world
