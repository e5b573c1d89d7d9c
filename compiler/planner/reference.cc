#include "compiler/planner/reference.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "compiler/planner/nba_view.h"

namespace vrpc::planner {

namespace {

using automata::Letter;
using automata::StateId;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Edge {
  int to;
  double len;
  std::vector<Letter> letters;
};

}  // namespace

ReferenceResult reference_optimum(const automata::Nba& nba, const Workspace& ws, Point start,
                                  double beta, const ReferenceOptions& opts) {
  auto t0 = std::chrono::steady_clock::now();
  ReferenceResult r;
  NbaView view(nba, ws);
  const Box b = ws.bounds();
  const int nx = static_cast<int>(std::ceil(b.width() / opts.cell));
  const int ny = static_cast<int>(std::ceil(b.height() / opts.cell));
  std::vector<Point> pts;
  std::vector<int> id(static_cast<std::size_t>(nx * ny), -1);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      Point p{b.min.x + (x + 0.5) * opts.cell, b.min.y + (y + 0.5) * opts.cell};
      if (ws.valid(p)) {
        id[static_cast<std::size_t>(y * nx + x)] = static_cast<int>(pts.size());
        pts.push_back(p);
      }
    }
  if (!ws.valid(start)) return r;
  const int s = static_cast<int>(pts.size());
  pts.push_back(start);
  r.vertices = pts.size();
  std::vector<std::vector<Edge>> adj(pts.size());
  const int offs[16][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 1},  {-1, 1},  {1, -1}, {-1, -1},
                           {2, 1}, {1, 2}, {-1, 2}, {-2, 1}, {-2, -1}, {-1, -2}, {1, -2}, {2, -1}};
  auto connect = [&](int u, int w) {
    if (!ws.valid(pts[static_cast<std::size_t>(u)], pts[static_cast<std::size_t>(w)])) return;
    double len = distance(pts[static_cast<std::size_t>(u)], pts[static_cast<std::size_t>(w)]);
    adj[static_cast<std::size_t>(u)].push_back(
        {w, len, segment_letters(ws, pts[static_cast<std::size_t>(u)], pts[static_cast<std::size_t>(w)])});
  };
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      int u = id[static_cast<std::size_t>(y * nx + x)];
      if (u < 0) continue;
      for (const auto& o : offs) {
        int x2 = x + o[0], y2 = y + o[1];
        if (x2 < 0 || y2 < 0 || x2 >= nx || y2 >= ny) continue;
        int w = id[static_cast<std::size_t>(y2 * nx + x2)];
        if (w >= 0) connect(u, w);
      }
    }
  // The start joins the vertices of the 5x5 cells around it, both ways.
  {
    int cx = static_cast<int>((start.x - b.min.x) / opts.cell);
    int cy = static_cast<int>((start.y - b.min.y) / opts.cell);
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
        int w = id[static_cast<std::size_t>(y * nx + x)];
        if (w >= 0) connect(s, w), connect(w, s);
      }
  }
  const std::size_t nq = view.num_states();
  auto node = [&](int v, StateId q) { return static_cast<std::size_t>(v) * nq + q; };
  using Item = std::pair<double, std::size_t>;
  // Dijkstra over the product from the given seeds; parent state kept.
  auto dijkstra = [&](const std::vector<std::pair<std::size_t, double>>& seeds,
                      std::vector<double>& dist, std::vector<StateId>* parent_q) {
    dist.assign(pts.size() * nq, kInf);
    if (parent_q) parent_q->assign(pts.size() * nq, static_cast<StateId>(-1));
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    for (auto [n, d] : seeds)
      if (d < dist[n]) dist[n] = d, pq.push({d, n});
    while (!pq.empty()) {
      auto [d, n] = pq.top();
      pq.pop();
      if (d > dist[n]) continue;
      int v = static_cast<int>(n / nq);
      StateId q = static_cast<StateId>(n % nq);
      for (const Edge& e : adj[static_cast<std::size_t>(v)])
        for (StateId q2 : view.advance(q, e.letters)) {
          std::size_t m = node(e.to, q2);
          if (d + e.len < dist[m]) {
            dist[m] = d + e.len;
            if (parent_q) (*parent_q)[m] = q;
            pq.push({dist[m], m});
          }
        }
    }
  };
  std::vector<double> pre;
  std::vector<StateId> parent_q;
  std::vector<std::pair<std::size_t, double>> roots;
  for (StateId q : view.advance(view.initial(), {ws.label(start)})) roots.push_back({node(s, q), 0.0});
  dijkstra(roots, pre, &parent_q);

  // Cycle sources: accepting product nodes, entries first, then by prefix cost.
  std::vector<std::pair<double, std::size_t>> entries, others;
  for (std::size_t n = 0; n < pre.size(); ++n) {
    StateId q = static_cast<StateId>(n % nq);
    if (!view.accepting(q) || pre[n] == kInf) continue;
    (parent_q[n] != q ? entries : others).push_back({pre[n], n});
  }
  std::sort(entries.begin(), entries.end());
  std::sort(others.begin(), others.end());
  std::vector<std::size_t> sources;
  for (auto& e : entries) sources.push_back(e.second);
  for (auto& e : others) sources.push_back(e.second);
  if (sources.size() > opts.max_cycle_sources) sources.resize(opts.max_cycle_sources);
  r.cycle_sources = sources.size();

  double best = kInf;
  std::vector<double> cyc;
  for (std::size_t c : sources) {
    if (pre[c] >= best) continue;  // the cycle cannot be negative
    int v = static_cast<int>(c / nq);
    StateId q = static_cast<StateId>(c % nq);
    double cycle = kInf;
    std::vector<StateId> stay = view.advance(q, {ws.label(pts[static_cast<std::size_t>(v)])});
    if (std::binary_search(stay.begin(), stay.end(), q)) cycle = 0;
    if (cycle > 0) {
      std::vector<std::pair<std::size_t, double>> seeds;
      for (const Edge& e : adj[static_cast<std::size_t>(v)])
        for (StateId q2 : view.advance(q, e.letters)) seeds.push_back({node(e.to, q2), e.len});
      dijkstra(seeds, cyc, nullptr);
      cycle = cyc[c];
    }
    double total = pre[c] + beta * cycle;
    if (total < best) {
      best = total;
      r.found = true;
      r.prefix_cost = pre[c];
      r.suffix_cost = cycle;
      r.cost = total;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace vrpc::planner
