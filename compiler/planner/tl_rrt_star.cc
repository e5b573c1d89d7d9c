#include "compiler/planner/tl_rrt_star.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <sstream>

#include "compiler/automata/bdd_dict.h"
#include "compiler/ltl/print.h"
#include "compiler/planner/guide.h"
#include "compiler/planner/nba_view.h"
#include "compiler/planner/product_tree.h"

namespace vrpc::planner {

using automata::Letter;
using automata::StateId;

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kExact: return "exact";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kInfeasible: return "infeasible";
  }
  return "?";
}

using detail::ProductTree;
using detail::kEps;

struct TlRrtStar::Impl {
  /// A suffix tree rooted at an accepting prefix node.
  struct Suffix {
    int goal;  // prefix node
    std::unique_ptr<ProductTree> tree;
    std::vector<std::pair<int, double>> closings;  // (suffix node, closing length)
  };

  Impl(const automata::Nba& nba, const Workspace& ws, Point start, const PlannerParams& p)
      : ws(ws), params(p), view(nba, ws), start(start),
        rng(static_cast<std::uint64_t>(p.seed)) {
    std::vector<int> to_acc(view.num_states());
    for (StateId q = 0; q < view.num_states(); ++q) to_acc[q] = view.bias_to_acceptance(q);
    Box b = ws.bounds();
    double cell = std::clamp(std::sqrt(b.width() * b.height() / 8000.0), 0.1, 0.3);
    guide = std::make_unique<Guide>(ws, cell);
    prefix = std::make_unique<ProductTree>(view, ws, params, to_acc, *guide);
    start_valid = ws.valid(start);
    if (start_valid) {
      roots = view.advance(view.initial(), {ws.label(start)});
      prefix->add_root(start, roots);
      for (std::size_t i = 0; i < roots.size(); ++i) on_prefix_node(static_cast<int>(i));
    }
    feasible = start_valid && std::any_of(roots.begin(), roots.end(), [&](StateId q) {
                 return view.distance_to_acceptance(q) != kUnreachable;
               });
  }

  void on_prefix_node(int ni) {
    StateId q = prefix->node(ni).q;
    if (!view.accepting(q)) return;
    if (std::find(view.recurrent_accepting().begin(), view.recurrent_accepting().end(), q) ==
        view.recurrent_accepting().end())
      return;
    Point x = prefix->vertex(prefix->node(ni).vertex).x;
    // A cycle back to (x, q) ends by reading L(x) on an edge into q from a
    // state the cycle passes through (one reachable from q); a candidate
    // where no such edge holds can never close, and would only take a
    // suffix tree from one that can (`F D & G F C` on the lab: state q is
    // entered on D, but only a C letter returns to it).
    if (!can_close_at(q, ws.label(x))) return;
    // Keep candidates apart: one per NBA state and step-size neighbourhood.
    for (int g : goals)
      if (prefix->node(g).q == q &&
          distance(prefix->vertex(prefix->node(g).vertex).x, x) < params.step_size)
        return;
    goals.push_back(ni);
  }

  /// Whether some edge into q from a state reachable from q holds on `l`.
  bool can_close_at(StateId q, Letter l) {
    if (reach_from.empty()) {
      reach_from.assign(view.num_states(), std::vector<bool>(view.num_states(), false));
      for (StateId s = 0; s < view.num_states(); ++s) {
        std::vector<StateId> stack{s};
        reach_from[s][s] = true;
        while (!stack.empty()) {
          StateId a = stack.back();
          stack.pop_back();
          for (const NbaView::Edge& e : view.out(a))
            if (!reach_from[s][e.dst]) reach_from[s][e.dst] = true, stack.push_back(e.dst);
        }
      }
    }
    for (StateId p = 0; p < view.num_states(); ++p) {
      if (!reach_from[q][p]) continue;
      for (const NbaView::Edge& e : view.out(p))
        if (e.dst == q && e.guard.holds(l)) return true;
    }
    return false;
  }

  Suffix& suffix_for(int goal) {
    for (Suffix& s : suffixes)
      if (s.goal == goal) return s;
    StateId qf = prefix->node(goal).q;
    Point xf = prefix->vertex(prefix->node(goal).vertex).x;
    // Bias toward coming back to qf; qf itself counts as the length of the
    // shortest cycle through it, so the tree first leaves it.
    std::vector<int> d = view.distances_to(qf);
    int cycle = kUnreachable;
    for (bool likely : {true, false}) {
      for (const NbaView::Edge& e : view.out(qf))
        if ((likely ? e.likely : e.possible) && e.dst != qf && d[e.dst] != kUnreachable)
          cycle = std::min(cycle, d[e.dst] + 1);
      if (cycle != kUnreachable) break;
    }
    d[qf] = cycle;
    auto tree = std::make_unique<ProductTree>(view, ws, params, d, *guide);
    tree->add_root(xf, {qf});
    suffixes.push_back({goal, std::move(tree), {}});
    Suffix& s = suffixes.back();
    // Staying put closes the loop when qf loops on L(xf).
    std::vector<StateId> stay = view.advance(qf, {ws.label(xf)});
    if (std::binary_search(stay.begin(), stay.end(), qf)) s.closings.push_back({0, 0.0});
    ++stats.suffix_trees;
    return s;
  }

  void check_closing(Suffix& s, int ni) {
    const ProductTree& t = *s.tree;
    Point x = t.vertex(t.node(ni).vertex).x;
    StateId qf = prefix->node(s.goal).q;
    Point xf = prefix->vertex(prefix->node(s.goal).vertex).x;
    double d = distance(x, xf);
    if (d > params.near_radius || !ws.valid(x, xf)) return;
    std::vector<StateId> next = view.advance(t.node(ni).q, segment_letters(ws, x, xf));
    if (std::binary_search(next.begin(), next.end(), qf)) s.closings.push_back({ni, d});
  }

  /// The current top candidates (by prefix cost) that get suffix trees.
  std::vector<int> active_goals() const {
    std::vector<int> g = goals;
    std::stable_sort(g.begin(), g.end(),
                     [&](int a, int b) { return prefix->node(a).cost < prefix->node(b).cost; });
    if (g.size() > static_cast<std::size_t>(params.suffix_candidates))
      g.resize(static_cast<std::size_t>(params.suffix_candidates));
    return g;
  }

  void update_best(double now) {
    double best_cost = best.empty() ? INFINITY : best.cost;
    const Suffix* bs = nullptr;
    std::pair<int, double> bc{-1, 0};
    double bt = INFINITY;
    for (const Suffix& s : suffixes) {
      for (const auto& c : s.closings) {
        double cyc = s.tree->node(c.first).cost + c.second;
        double total = prefix->node(s.goal).cost + params.beta * cyc;
        if (total < bt - kEps) bt = total, bs = &s, bc = c;
      }
    }
    if (!bs || bt >= best_cost - kEps) {
      if (bs && !best.empty()) refresh_best(*bs, bc);  // same plan, costs may have dropped
      return;
    }
    refresh_best(*bs, bc);
    if (stats.first_solution_seconds < 0) {
      stats.first_solution_seconds = now;
      stats.first_solution_iteration = stats.iterations;
    }
    stats.history.push_back({stats.iterations, now, best.cost});
  }

  void refresh_best(const Suffix& s, std::pair<int, double> closing) {
    Lasso l;
    l.prefix = prefix->path_to(s.goal);
    l.suffix = s.tree->path_to(closing.first);
    l.prefix_cost = prefix->node(s.goal).cost;
    l.suffix_cost = s.tree->node(closing.first).cost + closing.second;
    l.cost = l.prefix_cost + params.beta * l.suffix_cost;
    if (best.empty() || l.cost <= best.cost + kEps) best = std::move(l);
  }

  PlanStatus solve(const Termination& t) {
    if (!feasible) return PlanStatus::kInfeasible;
    auto t0 = std::chrono::steady_clock::now();
    double base = stats.seconds;
    std::uint64_t done = 0;
    while (done < t.iterations) {
      for (int ni : prefix->grow(rng)) on_prefix_node(ni);
      ++done;
      ++stats.iterations;
      for (int g : active_goals()) {
        Suffix& s = suffix_for(g);
        for (int ni : s.tree->grow(rng)) check_closing(s, ni);
        ++done;
        ++stats.iterations;
      }
      double now = base + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if ((stats.iterations & 15) == 0 || best.empty()) update_best(now);
      if (now - base >= t.seconds) break;
    }
    stats.seconds = base + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    update_best(stats.seconds);
    stats.prefix_nodes = prefix->num_nodes();
    stats.suffix_nodes = 0;
    for (const Suffix& s : suffixes) stats.suffix_nodes += s.tree->num_nodes();
    return best.empty() ? PlanStatus::kTimeout : PlanStatus::kExact;
  }

  std::string dump() const {
    std::ostringstream ss;
    ss << "goals " << goals.size() << " suffixes " << suffixes.size() << "\n";
    for (const Suffix& s : suffixes) {
      ss << " goal node " << s.goal << " q " << prefix->node(s.goal).q << " at " << prefix->vertex(prefix->node(s.goal).vertex).x.x << "," << prefix->vertex(prefix->node(s.goal).vertex).x.y << " nodes " << s.tree->num_nodes() << " closings " << s.closings.size() << " per state:";
      for (StateId q = 0; q < view.num_states(); ++q) ss << " " << s.tree->nodes_in(q).size();
      ss << "\n" << s.tree->closest_summary();
    }
    return ss.str();
  }

  std::string explain() const {
    std::ostringstream ss;
    if (!start_valid) return "the start position is in collision or outside the map";
    if (!feasible && view.distance_to_acceptance(view.initial()) != kUnreachable) {
      // The automaton could accept from its initial state, but not after
      // the first letter the robot reads: the label where it starts.
      const std::string l = automata::letter_set_string(ws.label(start), ws.props());
      if (roots.empty())
        return "the start's label " + l +
               " is refused by the automaton's initial state: the task forbids where the robot "
               "starts (the word of every path begins with the label at the start)";
      ss << "the start's label " << l << " leads only to NBA state";
      ss << (roots.size() == 1 ? " " : "s ");
      for (std::size_t i = 0; i < roots.size(); ++i) ss << (i ? ", " : "") << roots[i];
      ss << ", from which no accepting cycle is reachable through guards this map can satisfy";
      return ss.str();
    }
    if (!feasible) {
      ss << "no accepting cycle of the automaton is reachable through guards this map can satisfy";
      std::mt19937_64 probe(0);
      std::string missing;
      for (std::size_t i = 0; i < ws.props().size(); ++i)
        if (!ws.sample_where(i, probe)) missing += (missing.empty() ? "" : ", ") + ltl::to_string(ws.props()[i]);
      if (!missing.empty()) ss << "; propositions that hold nowhere on the map: " << missing;
      return ss.str();
    }
    if (!best.empty()) return "a plan was found";
    // The prefix tree's closest NBA state and the edges it still needs.
    StateId qbest = 0;
    int dbest = kUnreachable;
    for (StateId q = 0; q < view.num_states(); ++q)
      if (!prefix->nodes_in(q).empty() && view.bias_to_acceptance(q) < dbest)
        dbest = view.bias_to_acceptance(q), qbest = q;
    // Which NBA edges out of the best state reached would make progress, and
    // whether their propositions can be reached at all from the start.
    auto edges_text = [&](StateId q) {
      std::string out;
      for (const NbaView::Edge& e : view.out(q)) {
        if (e.dst == q || !e.likely) continue;
        if (view.bias_to_acceptance(e.dst) >= view.bias_to_acceptance(q)) continue;
        for (const automata::Cube& c : e.guard.cubes) {
          std::string lits, unreachable;
          for (std::size_t i = 0; i < ws.props().size(); ++i) {
            bool pos = (c.pos >> i) & 1, neg = (c.neg >> i) & 1;
            if (!pos && !neg) continue;
            lits += (lits.empty() ? "" : " & ") + std::string(neg ? "!" : "") + ltl::to_string(ws.props()[i]);
            if (pos && !std::isfinite(guide->distance_to(i, start)))
              unreachable += (unreachable.empty() ? "" : ", ") + ltl::to_string(ws.props()[i]);
          }
          out += "\n  NBA edge " + std::to_string(q) + " -> " + std::to_string(e.dst) + " needs " +
                 (lits.empty() ? std::string("1") : lits);
          if (!unreachable.empty())
            out += " (" + unreachable + ": no reachable instance or region from the start)";
        }
      }
      return out;
    };
    if (goals.empty()) {
      ss << "no accepting state reached in " << stats.iterations
         << " iterations: the prefix got to NBA state " << qbest << " (" << dbest
         << " edge(s) from acceptance)" << edges_text(qbest);
    } else {
      ss << "accepting states reached, but no suffix cycle closed back to them in "
         << stats.iterations << " iterations";
    }
    ss << "\n";
    ss << "  try more iterations (--iterations) or time (--time-limit)";
    return ss.str();
  }

  const Workspace& ws;
  PlannerParams params;
  NbaView view;
  Point start;
  std::mt19937_64 rng;
  bool start_valid = false;
  bool feasible = false;
  std::vector<StateId> roots;
  std::unique_ptr<Guide> guide;
  std::unique_ptr<ProductTree> prefix;
  std::vector<int> goals;
  std::vector<Suffix> suffixes;
  std::vector<std::vector<bool>> reach_from;  // reach_from[a][b]: b reachable from a (lazily)
  Lasso best;
  PlannerStats stats;
};

TlRrtStar::TlRrtStar(const automata::Nba& nba, const Workspace& ws, Point start,
                     const PlannerParams& params)
    : impl_(std::make_unique<Impl>(nba, ws, start, params)) {}
TlRrtStar::~TlRrtStar() = default;
PlanStatus TlRrtStar::solve(const Termination& t) { return impl_->solve(t); }
const Lasso& TlRrtStar::best() const { return impl_->best; }
const PlannerStats& TlRrtStar::stats() const { return impl_->stats; }
std::string TlRrtStar::explain() const { return impl_->explain(); }
std::string TlRrtStar::describe() const { return impl_->dump(); }

}  // namespace vrpc::planner
