#include "runtime/executive/router.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <tuple>

namespace vrpc::executive {

using world::Point;

std::string to_string(StepTarget::Kind k) {
  switch (k) {
    case StepTarget::Kind::kInstance:
      return "instance";
    case StepTarget::Kind::kRegion:
      return "region";
    case StepTarget::Kind::kExplore:
      return "explore";
    case StepTarget::Kind::kPoint:
      return "point";
  }
  return "point";
}

Point region_point(const world::World& world, const NavGrid& grid, const world::Region& r) {
  Point c{0, 0};
  for (const Point& v : r.polygon) c = c + v;
  c = (1.0 / r.polygon.size()) * c;
  // The free cell inside r nearest to c (search outward ring by ring).
  double best = std::numeric_limits<double>::infinity();
  Point out = c;
  for (int cell = 0; cell < grid.width() * grid.height(); ++cell) {
    if (!grid.free(cell)) continue;
    Point p = grid.centre(cell);
    double d = world::distance(p, c);
    if (d < best && world.in_region(r, p)) best = d, out = p;
  }
  return out;
}

std::vector<Place> places_from(const MissionModel& mission, const Knowledge& knowledge,
                               const NavGrid& grid, bool explore) {
  std::vector<Place> places;
  const auto& props = mission.props();
  std::vector<bool> has_instance(props.size(), false);
  for (const KnownInstance& k : knowledge.instances()) {
    if (k.missing) continue;
    int prop = -1;
    for (std::size_t i = 0; i < props.size(); ++i)
      if (knowledge.valid_for(static_cast<int>(i), k)) {
        has_instance[i] = true;
        if (prop < 0) prop = static_cast<int>(i);
      }
    if (prop < 0) continue;
    Place pl;
    pl.target.kind = StepTarget::Kind::kInstance;
    pl.target.prop = prop;
    pl.target.id = k.id;
    pl.target.point = k.position;
    pl.label = knowledge.expected_label(k.position);
    pl.reach = 0.85 * k.radius;
    places.push_back(pl);
  }
  for (std::size_t i = 0; i < props.size(); ++i) {
    const PropInfo& p = props[i];
    if (p.is_region) {
      const world::Region* r = mission.world().map().find_region(p.region);
      if (!r) continue;
      Place pl;
      pl.target.kind = StepTarget::Kind::kRegion;
      pl.target.prop = static_cast<int>(i);
      pl.target.region = r->name;
      pl.target.point = region_point(mission.world(), grid, *r);
      pl.label = knowledge.expected_label(pl.target.point);
      places.push_back(pl);
    } else if (explore && !has_instance[i]) {
      for (const world::Region* r : knowledge.unsearched_regions_for(static_cast<int>(i))) {
        Place pl;
        pl.target.kind = StepTarget::Kind::kExplore;
        pl.target.prop = static_cast<int>(i);
        pl.target.region = r->name;
        pl.target.point = region_point(mission.world(), grid, *r);
        // Optimistic: the object may be found there.
        pl.label = knowledge.expected_label(pl.target.point) | Letter{1} << i;
        places.push_back(pl);
      }
    }
  }
  return places;
}

std::optional<Route> route_to_acceptance(const MissionModel& mission, const NavGrid& grid, State q0,
                                         Point x, const std::vector<Place>& places,
                                         Letter travel_label, double start_reach) {
  const int nq = mission.num_states();
  const int np = static_cast<int>(places.size()) + 1;  // place 0: the robot's position
  auto point_of = [&](int p) { return p == 0 ? x : places[p - 1].target.point; };
  // Geodesic distances between places (one field per source place).
  std::vector<std::vector<double>> dist(np, std::vector<double>(np));
  auto reach_of = [&](int p) { return p == 0 ? start_reach : places[p - 1].reach; };
  for (int a = 0; a < np; ++a) {
    std::vector<double> field = grid.distance_field(point_of(a));
    for (int b = 0; b < np; ++b)
      dist[a][b] =
          a == b ? 0
                 : std::max(0.0, grid.distance_in(field, point_of(b)) - reach_of(a) - reach_of(b));
  }
  // Nodes (q, place, moved).
  auto id = [&](State q, int p, int moved) { return (q * np + p) * 2 + moved; };
  const int n = nq * np * 2;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(n, inf);
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  cost[id(q0, 0, 0)] = 0;
  open.push({0, id(q0, 0, 0)});
  int goal = -1;
  while (!open.empty()) {
    auto [c, node] = open.top();
    open.pop();
    if (c > cost[node]) continue;
    int moved = node % 2, p = (node / 2) % np;
    State q = node / 2 / np;
    if (moved && mission.accepting(q)) {
      goal = node;
      break;
    }
    auto relax = [&](int to, double nc) {
      if (nc < cost[to]) {
        cost[to] = nc;
        parent[to] = node;
        open.push({nc, to});
      }
    };
    for (const Edge& e : mission.out(q)) {
      if (e.dst == q) continue;
      // Departure: the travel label fires q → e.dst as the robot leaves.
      if (e.guard.holds(travel_label)) relax(id(e.dst, p, 1), c + 1e-6);
    }
    if (!mission.takes(q, q, travel_label)) continue;  // cannot travel in q
    for (int p2 = 1; p2 < np; ++p2) {
      if (p2 == p || dist[p][p2] == inf) continue;
      for (const Edge& e : mission.out(q))
        if (e.dst != q && e.guard.holds(places[p2 - 1].label))
          relax(id(e.dst, p2, 1), c + dist[p][p2]);
    }
  }
  if (goal < 0) return std::nullopt;
  std::vector<int> chain;
  for (int v = goal; v != -1; v = parent[v]) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());
  Route r;
  r.cost = cost[goal];
  std::vector<std::pair<State, State>> pending;
  for (std::size_t i = 1; i < chain.size(); ++i) {
    int a = chain[i - 1], b = chain[i];
    State qa = a / 2 / np, qb = b / 2 / np;
    int pa = (a / 2) % np, pb = (b / 2) % np;
    pending.push_back({qa, qb});
    if (pb != pa) {
      PlanStep s;
      s.from = pending.front().first;
      s.to = qb;
      s.edges = pending;
      s.target = places[pb - 1].target;
      r.steps.push_back(s);
      pending.clear();
    }
  }
  if (!pending.empty()) {
    PlanStep s;
    s.from = pending.front().first;
    s.to = pending.back().second;
    s.edges = pending;
    int p = (goal / 2) % np;
    s.target.kind = StepTarget::Kind::kPoint;
    s.target.point = point_of(p);
    r.steps.push_back(s);
  }
  return r;
}

}  // namespace vrpc::executive
