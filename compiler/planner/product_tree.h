// The product tree of TL-RRT* (internal to compiler/planner): vertices are
// workspace points, each carrying one product node per NBA state reached
// there; growth, RRT* choose-parent and rewiring, one-hop state spreading.
// See tl_rrt_star.h for the algorithm and docs/PLANNING.md for the design.
#pragma once

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "compiler/planner/guide.h"
#include "compiler/planner/lasso.h"
#include "compiler/planner/nba_view.h"
#include "compiler/planner/params.h"
#include "compiler/planner/workspace.h"

namespace vrpc::planner::detail {

using automata::Letter;
using automata::StateId;

constexpr double kEps = 1e-9;

/// One tree over product states (x, q). Vertices are workspace points; each
/// vertex carries the product nodes (one per NBA state) that sit there.
class ProductTree {
 public:
  struct Node {
    int vertex;
    StateId q;
    int parent;  // -1 for roots
    double cost;
    std::vector<int> children;
  };
  struct Vertex {
    Point x;
    std::vector<int> nodes;
  };

  ProductTree(const NbaView& view, const Workspace& ws, const PlannerParams& p,
              std::vector<int> bias_distance, const Guide& guide)
      : view_(view), ws_(ws), p_(p), guide_(guide), dist_(std::move(bias_distance)),
        by_state_(view.num_states()), nn_state_(view.num_states()),
        closest_(view.num_states(), std::vector<std::vector<std::pair<float, int>>>(ws.props().size())) {
    auto d = [this](const int& a, const int& b) { return distance(pos(a), pos(b)); };
    nn_.setDistanceFunction(d);
    for (auto& n : nn_state_) {
      n = std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<int>>();
      n->setDistanceFunction(d);
    }
  }

  /// Adds a root vertex at x with product nodes for `states`, cost 0.
  void add_root(Point x, const std::vector<StateId>& states) {
    int v = add_vertex(x);
    for (StateId q : states) add_node(v, q, -1, 0);
  }

  const Node& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  const Vertex& vertex(int i) const { return vertices_[static_cast<std::size_t>(i)]; }
  std::size_t num_nodes() const { return nodes_.size(); }
  const std::vector<int>& nodes_in(StateId q) const { return by_state_[q]; }
  /// Per NBA state, the guide distance of its vertex closest to each proposition.
  std::string closest_summary() const {
    std::ostringstream ss;
    for (StateId q = 0; q < closest_.size(); ++q) {
      ss << "   q" << q << ":";
      for (const auto& l : closest_[q]) {
        if (l.empty()) ss << " -";
        else ss << " " << l.front().first << "@(" << vertex(l.front().second).x.x << "," << vertex(l.front().second).x.y << ")";
      }
      ss << "\n";
    }
    return ss.str();
  }

  /// The path of product steps from a root to node i.
  std::vector<LassoStep> path_to(int i) const {
    std::vector<LassoStep> out;
    for (; i >= 0; i = node(i).parent) out.push_back({vertex(node(i).vertex).x, node(i).q});
    std::reverse(out.begin(), out.end());
    return out;
  }

  /// One sampling iteration; returns the product nodes it created.
  std::vector<int> grow(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u01(0, 1);
    Box b = ws_.bounds();
    auto uniform = [&] {
      return Point{b.min.x + u01(rng) * (b.max.x - b.min.x), b.min.y + u01(rng) * (b.max.y - b.min.y)};
    };
    // Grow the layer of one NBA state (an RRT per layer, joined by the NBA
    // transitions found at every new point): toward where the next guard
    // holds with probability goal_bias, else toward a uniform sample.
    std::optional<StateId> q_from = pick_source_state(rng);
    if (!q_from) return {};
    std::optional<std::pair<Point, int>> target;
    if (u01(rng) < p_.goal_bias) target = pick_target(*q_from, rng);
    Point x_rand = target ? target->first : uniform();
    query_ = x_rand;
    int near_vertex = target && target->second >= 0 ? target->second
                                                    : nn_state_[*q_from]->nearest(-1);
    Point from = vertex(near_vertex).x;
    double d = distance(from, x_rand);
    if (d < kEps) return {};
    Point x_new = d <= p_.step_size ? x_rand : lerp(from, x_rand, p_.step_size / d);
    if (!ws_.valid(x_new)) return {};

    // Near vertices, in a deterministic order.
    double n = static_cast<double>(vertices_.size()) + 1;
    double r = std::max(p_.step_size * 1.001,
                        std::min(p_.near_radius, p_.gamma * std::sqrt(std::log(n) / n)));
    // k-nearest RRT* (k = e(1 + 1/d) log n, d = 2) within the radius: the
    // radius alone lets biased sampling pile hundreds of vertices into one
    // neighbourhood.
    std::vector<int> near;
    query_ = x_new;
    std::size_t k = static_cast<std::size_t>(std::ceil(4.08 * std::log(n))) + 1;
    nn_.nearestK(-1, k, near);
    near.erase(std::remove_if(near.begin(), near.end(),
                              [&](int v) { return distance(vertex(v).x, x_new) > r; }),
               near.end());
    {
      std::vector<std::pair<double, int>> by_distance;
      by_distance.reserve(near.size());
      for (int v : near) by_distance.emplace_back(distance(vertex(v).x, x_new), v);
      std::sort(by_distance.begin(), by_distance.end());
      if (!by_distance.empty() && by_distance[0].first < 1e-6) return {};
      for (std::size_t i = 0; i < near.size(); ++i) near[i] = by_distance[i].second;
    }

    // Choose parents: best cost per NBA state reachable at x_new.
    struct Best {
      int parent = -1;
      double cost = 0;
    };
    std::map<StateId, Best> best;
    std::vector<int> connectable;
    for (int v : near) {
      Point xv = vertex(v).x;
      if (!ws_.valid(xv, x_new)) continue;
      connectable.push_back(v);
      std::vector<Letter> letters = segment_letters(ws_, xv, x_new);
      double len = distance(xv, x_new);
      for (int ni : vertex(v).nodes) {
        for (StateId q2 : view_.advance(node(ni).q, letters)) {
          double c = node(ni).cost + len;
          auto it = best.find(q2);
          if (it == best.end() || c < it->second.cost - kEps) best[q2] = {ni, c};
        }
      }
    }
    if (best.empty()) return {};
    int vnew = add_vertex(x_new);
    std::vector<int> created;
    for (auto& [q2, bst] : best) created.push_back(add_node(vnew, q2, bst.parent, bst.cost));

    // Rewire the near nodes through the new ones, and spread the new NBA
    // states one hop: a near vertex that has no node in a state the new
    // nodes reach gets one (so every layer reuses the points other layers
    // explored, instead of growing its own tree from scratch).
    const std::size_t new_count = created.size();
    for (int v : connectable) {
      Point xv = vertex(v).x;
      std::vector<Letter> letters = segment_letters(ws_, x_new, xv);
      double len = distance(xv, x_new);
      for (std::size_t k = 0; k < new_count; ++k) {
        int m = created[k];
        for (StateId q2 : view_.advance(node(m).q, letters)) {
          double c = node(m).cost + len;
          int existing = -1;
          for (int ni : vertex(v).nodes)
            if (node(ni).q == q2) existing = ni;
          if (existing < 0) {
            created.push_back(add_node(v, q2, m, c));
          } else if (c < node(existing).cost - kEps && node(existing).parent >= 0) {
            reparent(existing, m, c);
          }
        }
      }
    }
    return created;
  }

 private:
  Point pos(int i) const { return i < 0 ? query_ : vertex(i).x; }

  int add_vertex(Point x) {
    vertices_.push_back({x, {}});
    int v = static_cast<int>(vertices_.size() - 1);
    nn_.add(v);
    return v;
  }

  int add_node(int v, StateId q, int parent, double cost) {
    nodes_.push_back({v, q, parent, cost, {}});
    int i = static_cast<int>(nodes_.size() - 1);
    vertices_[static_cast<std::size_t>(v)].nodes.push_back(i);
    if (parent >= 0) nodes_[static_cast<std::size_t>(parent)].children.push_back(i);
    by_state_[q].push_back(i);
    // The per-state index holds vertices that carry a node in state q.
    nn_state_[q]->add(v);
    note_closest(v, q);
    return i;
  }

  void reparent(int ni, int new_parent, double new_cost) {
    Node& n = nodes_[static_cast<std::size_t>(ni)];
    auto& siblings = nodes_[static_cast<std::size_t>(n.parent)].children;
    siblings.erase(std::find(siblings.begin(), siblings.end(), ni));
    n.parent = new_parent;
    nodes_[static_cast<std::size_t>(new_parent)].children.push_back(ni);
    double delta = new_cost - n.cost;
    std::vector<int> stack{ni};
    while (!stack.empty()) {
      int k = stack.back();
      stack.pop_back();
      nodes_[static_cast<std::size_t>(k)].cost += delta;
      for (int c : nodes_[static_cast<std::size_t>(k)].children) stack.push_back(c);
    }
  }

  /// The NBA state to grow from: the present state closest to the target
  /// most of the time, another present state otherwise.
  std::optional<StateId> pick_source_state(std::mt19937_64& rng) {
    std::vector<StateId> present, closest;
    int dmin = kUnreachable;
    for (StateId q = 0; q < by_state_.size(); ++q) {
      if (by_state_[q].empty() || dist_[q] == kUnreachable) continue;
      present.push_back(q);
      if (dist_[q] < dmin) dmin = dist_[q], closest.clear();
      if (dist_[q] == dmin) closest.push_back(q);
    }
    if (present.empty()) return std::nullopt;
    std::uniform_real_distribution<double> u01(0, 1);
    const auto& pool = u01(rng) < 0.8 ? closest : present;
    return pool[std::uniform_int_distribution<std::size_t>(0, pool.size() - 1)(rng)];
  }

  /// A point where the guard of an NBA edge leading closer to the target
  /// holds (from q_from), or nullopt.
  std::optional<std::pair<Point, int>> pick_target(StateId q_from, std::mt19937_64& rng) {
    std::vector<const NbaView::Edge*> edges;
    auto collect = [&](bool likely, bool descending) {
      for (const NbaView::Edge& e : view_.out(q_from))
        if ((likely ? e.likely : e.possible) && dist_[e.dst] != kUnreachable &&
            (!descending || dist_[e.dst] < dist_[q_from]))
          edges.push_back(&e);
    };
    collect(true, true);
    if (edges.empty()) collect(false, true);
    if (edges.empty()) collect(true, false);  // at the target: any edge that can come back
    if (edges.empty()) return std::nullopt;
    const NbaView::Edge& e =
        *edges[std::uniform_int_distribution<std::size_t>(0, edges.size() - 1)(rng)];
    const auto& cubes = e.guard.cubes;
    if (cubes.empty()) return std::nullopt;
    const automata::Cube& c = cubes[std::uniform_int_distribution<std::size_t>(0, cubes.size() - 1)(rng)];
    std::vector<std::size_t> pos;
    for (std::size_t i = 0; i < 64; ++i)
      if (c.pos >> i & 1) pos.push_back(i);
    if (pos.empty()) return std::nullopt;  // only negations: uniform sampling does it
    std::size_t i = pos[std::uniform_int_distribution<std::size_t>(0, pos.size() - 1)(rng)];
    // Walk down the geodesic field from one of the layer's vertices closest
    // to where the proposition holds; once there, sample inside.
    const auto& best = closest_[q_from][i];
    if (!best.empty()) {
      int v = best[std::uniform_int_distribution<std::size_t>(0, best.size() - 1)(rng)].second;
      Point x = vertex(v).x;
      if (guide_.distance_to(i, x) > 0 && std::isfinite(guide_.distance_to(i, x))) {
        std::uniform_real_distribution<double> jitter(-0.5 * guide_.cell(), 0.5 * guide_.cell());
        Point y = guide_.descend(i, x, 0.8 * p_.step_size);
        return std::make_pair(Point{y.x + jitter(rng), y.y + jitter(rng)}, v);
      }
    }
    if (auto x = ws_.sample_where(i, rng)) return std::make_pair(*x, -1);
    return std::nullopt;
  }

  /// Keeps, per NBA state and proposition, the vertices nearest (by the
  /// guide) to where the proposition holds.
  void note_closest(int v, StateId q) {
    constexpr std::size_t kKeep = 12;
    for (std::size_t i = 0; i < closest_[q].size(); ++i) {
      float d = static_cast<float>(guide_.distance_to(i, vertex(v).x));
      if (!std::isfinite(d)) continue;
      auto& list = closest_[q][i];
      if (list.size() == kKeep && d >= list.back().first) continue;
      list.insert(std::upper_bound(list.begin(), list.end(), std::make_pair(d, v)), {d, v});
      if (list.size() > kKeep) list.pop_back();
    }
  }

  const NbaView& view_;
  const Workspace& ws_;
  const PlannerParams& p_;
  const Guide& guide_;
  std::vector<int> dist_;
  std::vector<Vertex> vertices_;
  std::vector<Node> nodes_;
  std::vector<std::vector<int>> by_state_;
  Point query_;
  ompl::NearestNeighborsGNATNoThreadSafety<int> nn_;
  std::vector<std::unique_ptr<ompl::NearestNeighborsGNATNoThreadSafety<int>>> nn_state_;
  // closest_[q][prop]: (guide distance, vertex), ascending.
  std::vector<std::vector<std::vector<std::pair<float, int>>>> closest_;
};


}  // namespace vrpc::planner::detail
