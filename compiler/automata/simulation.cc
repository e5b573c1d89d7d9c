#include "compiler/automata/simulation.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <unordered_map>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/letter_set.h"
#include "compiler/common/scratch.h"

namespace vrpc::automata {

namespace {

/// The greatest simulation of the states of a graph given by `succ` (per
/// state, its edges): `cls[s]` is the class of s under mutual simulation
/// and `simulates(i, j)` says class j simulates class i. States with different
/// `label` never simulate each other in the direction where the simulating
/// state lacks a label bit (labels must be included).
struct Simulation {
  std::vector<std::size_t> cls;
  std::vector<char> sim;  // row-major, num_classes x num_classes
  std::size_t num_classes = 1;
  bool simulates(std::size_t i, std::size_t j) const { return sim[i * num_classes + j] != 0; }
};

/// The same greatest simulation as compute_simulation, computed on explicit
/// letter sets when the guards depend on at most 8 variables and the
/// automaton is small (no BDD is built: the relation is refined state by
/// state, each round costing the square of the number of edges); nullopt
/// otherwise.
std::optional<Simulation> explicit_simulation(const std::vector<std::vector<TgbaEdge>>& succ,
                                              unsigned k, const std::vector<unsigned>& label) {
  const std::size_t n = succ.size();
  // Each round tests every pair of states against every pair of their edges.
  std::size_t num_edges = 0;
  for (const auto& edges : succ) num_edges += edges.size();
  if (n > 64 || num_edges > 400) return std::nullopt;
  Scratch scratch;
  std::pmr::memory_resource* mem = scratch.get();
  std::pmr::vector<int> guards(mem);
  guards.reserve(num_edges);
  for (const auto& edges : succ)
    for (const TgbaEdge& e : edges) guards.push_back(e.guard.id());
  std::optional<LetterSpace> space = LetterSpace::of_roots(guards, mem);
  if (!space) return std::nullopt;
  const unsigned words = space->words();
  const Marks kmask = k >= 64 ? ~Marks{0} : (Marks{1} << k) - 1;
  // The letters of every edge, state after state (edge j of s at first[s] + j).
  std::pmr::vector<std::uint32_t> first(n + 1, 0, mem);
  for (std::size_t s = 0; s < n; ++s)
    first[s + 1] = first[s] + static_cast<std::uint32_t>(succ[s].size());
  std::pmr::vector<LetterSet> mask(mem);
  mask.reserve(first[n]);
  // The edges end to end: destination and marks (within the k sets).
  struct Edge {
    std::uint32_t dst;
    Marks acc;
  };
  std::pmr::vector<Edge> edge(mem);
  edge.reserve(first[n]);
  for (std::size_t s = 0; s < n; ++s)
    for (const TgbaEdge& e : succ[s]) {
      mask.push_back(space->letters(e.guard));
      edge.push_back({e.dst, e.acc & kmask});
    }
  // rel[s * n + t]: t simulates s.
  std::pmr::vector<char> rel(n * n, 1, mem);
  // Every edge of s is covered, letter for letter, by edges of t with at
  // least its marks to states simulating its destination. On one word of
  // letters (up to 6 variables, most automata) without the word loop.
  auto simulates = [&](std::size_t s, std::size_t t) {
    if (!label.empty() && (label[s] & ~label[t]) != 0) return false;
    for (std::uint32_t i = first[s]; i < first[s + 1]; ++i) {
      const Marks acc = edge[i].acc;
      const char* row = rel.data() + std::size_t{edge[i].dst} * n;
      if (words == 1) {
        std::uint64_t cover = 0;
        for (std::uint32_t j = first[t]; j < first[t + 1]; ++j)
          if ((acc & ~edge[j].acc) == 0 && row[edge[j].dst]) cover |= mask[j][0];
        if ((mask[i][0] & ~cover) != 0) return false;
        continue;
      }
      LetterSet cover{};
      for (std::uint32_t j = first[t]; j < first[t + 1]; ++j) {
        if ((acc & ~edge[j].acc) != 0 || !row[edge[j].dst]) continue;
        for (unsigned w = 0; w < words; ++w) cover[w] |= mask[j][w];
      }
      if (!space->subset(mask[i], cover)) return false;
    }
    return true;
  };
  // Refined in place (a pair is dropped only when it fails against a
  // relation containing the greatest simulation, so in-place removal
  // reaches the same fixpoint); after the first pass, only the pairs of
  // states with a successor whose row changed are tested again.
  std::pmr::vector<char> dirty(n, 1, mem), next_dirty(n, 0, mem);
  for (bool first_pass = true;; first_pass = false) {
    std::fill(next_dirty.begin(), next_dirty.end(), 0);
    bool changed = false;
    for (std::size_t s = 0; s < n; ++s) {
      bool need = first_pass;
      for (std::uint32_t i = first[s]; i < first[s + 1] && !need; ++i) need = dirty[edge[i].dst];
      if (!need) continue;
      for (std::size_t t = 0; t < n; ++t)
        if (t != s && rel[s * n + t] && !simulates(s, t)) {
          rel[s * n + t] = 0;
          next_dirty[s] = 1;
          changed = true;
        }
    }
    if (!changed) break;
    dirty.swap(next_dirty);
  }
  Simulation res;
  res.cls.assign(n, 0);
  std::pmr::vector<std::size_t> rep(mem);
  for (std::size_t s = 0; s < n; ++s) {
    std::size_t c = 0;
    while (c < rep.size() && !(rel[s * n + rep[c]] && rel[rep[c] * n + s])) ++c;
    if (c == rep.size()) rep.push_back(s);
    res.cls[s] = c;
  }
  res.num_classes = rep.size();
  res.sim.assign(rep.size() * rep.size(), 0);
  for (std::size_t i = 0; i < rep.size(); ++i)
    for (std::size_t j = 0; j < rep.size(); ++j)
      res.sim[i * rep.size() + j] = rel[rep[i] * n + rep[j]];
  return res;
}

Simulation compute_simulation(const std::vector<std::vector<TgbaEdge>>& succ, unsigned k,
                              const std::vector<unsigned>& label, unsigned num_labels) {
  if (auto r = explicit_simulation(succ, k, label)) return std::move(*r);
  const std::size_t n = succ.size();
  const int base = bdd_num_ap_vars();
  auto need_vars = [&](std::size_t count) {
    int want = base + static_cast<int>(count);
    if (want > bdd_varnum()) bdd_extvarnum(std::max(want - bdd_varnum(), bdd_varnum() / 2 + 16));
  };
  auto mark_var = [&](unsigned j) { return base + static_cast<int>(j); };
  const unsigned fixed = k + num_labels;  // mark variables, then label variables
  auto class_var = [&](std::size_t c) { return base + static_cast<int>(fixed + c); };

  // Per edge, the part of its signature term not depending on classes; a
  // label bit b of s adds the term "label var b" alone, and edge terms
  // require every label variable false.
  need_vars(fixed);
  bdd no_label = bddtrue;
  for (unsigned b = 0; b < num_labels; ++b) no_label &= bdd_nithvar(mark_var(k + b));
  std::vector<std::vector<bdd>> edge_term(n);
  std::vector<bdd> label_term(n, bddfalse);
  for (StateId s = 0; s < n; ++s) {
    for (const TgbaEdge& e : succ[s]) {
      bdd t = e.guard & no_label;
      for (unsigned j = 0; j < k; ++j)
        if (!(e.acc >> j & 1)) t &= bdd_nithvar(mark_var(j));
      edge_term[s].push_back(t);
    }
    if (!label.empty())
      for (unsigned b = 0; b < num_labels; ++b)
        if (label[s] >> b & 1) label_term[s] |= bdd_ithvar(mark_var(k + b));
  }

  Simulation res;
  std::vector<std::size_t>& cls = res.cls;
  cls.assign(n, 0);
  std::size_t& num_classes = res.num_classes;
  std::vector<char>& sim = res.sim;  // num_classes x num_classes
  sim.assign(1, 1);
  std::vector<bdd> sig(n);
  for (;;) {
    need_vars(fixed + num_classes);
    std::vector<bdd> rel(num_classes, bddtrue);
    std::vector<int> vars;
    for (std::size_t i = 0; i < num_classes; ++i) {
      vars.clear();
      for (std::size_t j = 0; j < num_classes; ++j)
        if (sim[i * num_classes + j]) vars.push_back(class_var(j));
      rel[i] = bdd_makeset(vars.data(), static_cast<int>(vars.size()));
    }
    for (StateId s = 0; s < n; ++s) {
      bdd g = label_term[s];
      for (std::size_t i = 0; i < succ[s].size(); ++i)
        g |= edge_term[s][i] & rel[cls[succ[s][i].dst]];
      sig[s] = g;
    }
    std::unordered_map<int, std::size_t> class_of_sig;
    std::vector<bdd> class_sig;
    std::vector<std::size_t> ncls(n);
    for (StateId s = 0; s < n; ++s) {
      auto [it, fresh] = class_of_sig.emplace(sig[s].id(), class_sig.size());
      if (fresh) class_sig.push_back(sig[s]);
      ncls[s] = it->second;
    }
    const std::size_t nc = class_sig.size();
    // The relation only shrinks from one round to the next (greatest
    // fixpoint), so only pairs related in the previous round are tested.
    std::vector<std::size_t> old_class(nc);
    for (StateId s = 0; s < n; ++s) old_class[ncls[s]] = cls[s];
    std::vector<char> nsim(nc * nc, 0);
    for (std::size_t i = 0; i < nc; ++i)
      for (std::size_t j = 0; j < nc; ++j)
        nsim[i * nc + j] = i == j || (sim[old_class[i] * num_classes + old_class[j]] &&
                                      bdd_imp(class_sig[i], class_sig[j]) == bddtrue);
    // The class numbering follows the state order, so an unchanged
    // partition gives identical vectors.
    bool stable = nc == num_classes && ncls == cls && nsim == sim;
    cls = std::move(ncls);
    sim = std::move(nsim);
    num_classes = nc;
    if (stable) break;
  }

  return res;
}

/// The states of a quotient of `a` by the classes `cls` (no edges yet):
/// one state per class, named after its first state, with the initial
/// state's class initial. `rep` receives each class's first state.
Tgba quotient_states(const Tgba& a, const std::vector<std::size_t>& cls, std::size_t num_classes,
                     std::vector<StateId>& rep) {
  rep.assign(num_classes, UINT32_MAX);
  for (StateId s = 0; s < a.num_states(); ++s)
    if (rep[cls[s]] == UINT32_MAX) rep[cls[s]] = s;
  Tgba r;
  r.aps = a.aps;
  r.num_sets = a.num_sets;
  r.out.resize(num_classes);
  if (!a.names.empty())
    for (std::size_t c = 0; c < num_classes; ++c) r.names.push_back(a.names[rep[c]]);
  r.initial = static_cast<StateId>(cls[a.initial]);
  return r;
}

}  // namespace

namespace {

/// Removes from each edge e of `edges` the letters of the edges o that
/// dominate it (`dominates(e, o)`, o another edge), all computed from the
/// guards before any removal, then drops the edges left without a letter.
/// Guards that nothing dominates are not touched (no BDD operation).
template <class Dominates>
void prune_edges(std::vector<TgbaEdge>& edges, Dominates dominates) {
  thread_local std::vector<std::pair<std::size_t, bdd>> changes;
  changes.clear();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const TgbaEdge& e = edges[i];
    std::size_t j = 0;
    while (j < edges.size() && (j == i || !dominates(e, edges[j]))) ++j;
    if (j == edges.size()) continue;
    bdd g = e.guard;
    for (; j < edges.size(); ++j)
      if (j != i && dominates(e, edges[j])) g -= edges[j].guard;
    changes.emplace_back(i, g);
  }
  if (changes.empty()) return;
  for (auto& [i, g] : changes) edges[i].guard = g;
  changes.clear();
  std::erase_if(edges, [](const TgbaEdge& e) { return e.guard == bddfalse; });
}

/// Whether the quotient below would be `a` itself: every state its own
/// class (in order), and no edge that another edge of its state could
/// merge with or prune (at least its marks, to a state simulating its
/// destination, the destination itself included).
bool quotient_is_identity(const Tgba& a, const Simulation& simres) {
  const std::size_t n = a.num_states();
  if (simres.num_classes != n) return false;
  for (std::size_t s = 0; s < n; ++s)
    if (simres.cls[s] != s) return false;
  for (const auto& edges : a.out)
    for (const TgbaEdge& e : edges)
      for (const TgbaEdge& o : edges)
        if (&o != &e && (o.acc & e.acc) == e.acc && simres.simulates(e.dst, o.dst)) return false;
  return true;
}

Tgba direct_simulation_impl(const Tgba& a, Tgba* movable) {
  const std::size_t n = a.num_states();
  if (n <= 1) return movable ? std::move(*movable) : a;
  const unsigned k = a.num_sets;
  Simulation simres = compute_simulation(a.out, k, {}, 0);
  if (movable && quotient_is_identity(a, simres)) return std::move(*movable);
  const std::vector<std::size_t>& cls = simres.cls;
  const std::size_t num_classes = simres.num_classes;

  // Quotient: each class takes the edges of its first state.
  std::vector<StateId> rep;
  Tgba r = quotient_states(a, cls, num_classes, rep);
  for (std::size_t c = 0; c < num_classes; ++c) {
    r.out[c].reserve(a.out[rep[c]].size());
    for (const TgbaEdge& e : a.out[rep[c]])
      r.add_edge(static_cast<StateId>(c), static_cast<StateId>(cls[e.dst]), e.guard, e.acc);
    prune_edges(r.out[c], [&](const TgbaEdge& e, const TgbaEdge& o) {
      return (o.acc & e.acc) == e.acc && ((o.dst != e.dst && simres.simulates(e.dst, o.dst)) ||
                                          (o.dst == e.dst && o.acc != e.acc));
    });
  }
  return r;
}

}  // namespace

Tgba direct_simulation(const Tgba& a) { return direct_simulation_impl(a, nullptr); }

Tgba direct_simulation(Tgba&& a) { return direct_simulation_impl(a, &a); }

}  // namespace vrpc::automata

namespace vrpc::automata {

Tgba reverse_simulation(const Tgba& a, bool state_based) {
  const std::size_t n = a.num_states();
  if (n <= 1) return a;
  const unsigned k = a.num_sets;
  std::vector<std::vector<TgbaEdge>> pred(n);
  std::vector<unsigned> label(n, 0);
  label[a.initial] |= 1;
  for (StateId s = 0; s < n; ++s)
    for (const TgbaEdge& e : a.out[s]) {
      pred[e.dst].push_back({s, e.guard, e.acc});
      if (state_based && e.acc != 0) label[s] |= 2;
    }
  {
    // Equivalent states have the same label and the same letters on
    // incoming edges: when no two states agree on both, nothing merges.
    std::unordered_map<long long, int> seen;
    bool candidate = false;
    for (StateId s = 0; s < n && !candidate; ++s) {
      bdd in = bddfalse;
      for (const TgbaEdge& e : pred[s]) in |= e.guard;
      long long key = static_cast<long long>(in.id()) * 4 + label[s];
      candidate = !seen.emplace(key, 0).second;
    }
    if (!candidate) return a;
  }
  Simulation simres = compute_simulation(pred, k, label, state_based ? 2 : 1);
  const std::vector<std::size_t>& cls = simres.cls;
  const std::size_t num_classes = simres.num_classes;
  if (num_classes == n) return a;

  // Quotient: a class takes the edges of all its states (every run of the
  // quotient is dominated, step by step, by a run of `a`).
  std::vector<StateId> rep;
  Tgba r = quotient_states(a, cls, num_classes, rep);
  {
    std::vector<std::size_t> edges(num_classes, 0);  // at most, per class
    for (StateId s = 0; s < n; ++s) edges[cls[s]] += a.out[s].size();
    for (std::size_t c = 0; c < num_classes; ++c) r.out[c].reserve(edges[c]);
  }
  for (StateId s = 0; s < n; ++s)
    for (const TgbaEdge& e : a.out[s])
      r.add_edge(static_cast<StateId>(cls[s]), static_cast<StateId>(cls[e.dst]), e.guard, e.acc);
  for (auto& edges : r.out)
    prune_edges(edges, [](const TgbaEdge& e, const TgbaEdge& o) {
      return o.dst == e.dst && (o.acc & e.acc) == e.acc && o.acc != e.acc;
    });
  return r;
}

}  // namespace vrpc::automata
