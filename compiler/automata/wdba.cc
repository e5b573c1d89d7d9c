#include "compiler/automata/wdba.h"

#include <algorithm>
#include <deque>
#include <map>
#include <memory_resource>
#include <span>
#include <unordered_map>
#include <vector>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/letter_set.h"
#include "compiler/automata/tgba.h"
#include "compiler/common/flat_map.h"
#include "compiler/common/scratch.h"

namespace vrpc::automata {

namespace {

using Adj = std::pmr::vector<std::pmr::vector<std::uint32_t>>;

/// Tarjan SCCs over every node of `adj` (iterative); returns the component
/// of each node. Temporaries and result in `mem`.
std::pmr::vector<int> scc_all(const Adj& adj, int& count, std::pmr::memory_resource* mem) {
  const std::size_t n = adj.size();
  std::pmr::vector<int> index(n, -1, mem), low(n, 0, mem), comp(n, -1, mem);
  std::pmr::vector<char> on(n, 0, mem);
  std::pmr::vector<std::uint32_t> stack(mem);
  std::pmr::vector<std::pair<std::uint32_t, std::size_t>> call(mem);
  int counter = 0;
  count = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    auto push = [&](std::uint32_t s) {
      index[s] = low[s] = counter++;
      stack.push_back(s);
      on[s] = true;
      call.emplace_back(s, 0);
    };
    push(root);
    while (!call.empty()) {
      auto& [s, next] = call.back();
      if (next < adj[s].size()) {
        std::uint32_t d = adj[s][next++];
        if (index[d] < 0)
          push(d);
        else if (on[d])
          low[s] = std::min(low[s], index[d]);
        continue;
      }
      std::uint32_t done = s;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
      if (low[done] == index[done]) {
        std::uint32_t x;
        do {
          x = stack.back();
          stack.pop_back();
          on[x] = false;
          comp[x] = count;
        } while (x != done);
        ++count;
      }
    }
  }
  return comp;
}

/// Weak acceptance, usefulness and colours of a subset automaton: `dadj`
/// lists the successors of each subset (one per edge), `sets` the states of
/// `a` in each subset, and `meets(p, i, q, j)` whether edge i of subset p
/// and edge j of state q of `a` share a letter.
template <class Sets, class Meets>
void weak_colors(const Adj& dadj, const Sets& sets, const Nba& a, Meets meets,
                 std::vector<bool>& acc, std::vector<bool>& useful,
                 std::pmr::memory_resource* mem) {
  const std::size_t n = dadj.size();
  int ncomp = 0;
  std::pmr::vector<int> comp = scc_all(dadj, ncomp, mem);
  // Product nodes (subset, state of a) inside each component; the subsets
  // are sorted, so node (p, q) is offset[p] plus the rank of q in sets[p].
  std::pmr::vector<std::uint32_t> offset(n + 1, 0, mem);
  for (StateId p = 0; p < n; ++p)
    offset[p + 1] = offset[p] + static_cast<std::uint32_t>(sets[p].size());
  std::pmr::vector<std::pair<StateId, StateId>> pnode(mem);
  pnode.reserve(offset[n]);
  for (StateId p = 0; p < n; ++p)
    for (StateId q : sets[p]) pnode.emplace_back(p, q);
  Adj padj(pnode.size(), mem);
  for (std::uint32_t i = 0; i < pnode.size(); ++i) {
    auto [p, q] = pnode[i];
    for (std::size_t k = 0; k < dadj[p].size(); ++k) {
      const StateId dst = dadj[p][k];
      if (comp[dst] != comp[p]) continue;
      for (std::size_t j = 0; j < a.out[q].size(); ++j)
        if (meets(p, k, q, j)) {
          const auto& set = sets[dst];
          auto it = std::lower_bound(set.begin(), set.end(), a.out[q][j].dst);
          if (it != set.end() && *it == a.out[q][j].dst)
            padj[i].push_back(offset[dst] + static_cast<std::uint32_t>(it - set.begin()));
        }
    }
  }
  int npcomp = 0;
  std::pmr::vector<int> pcomp = scc_all(padj, npcomp, mem);
  std::pmr::vector<char> pcomp_cycle(npcomp, 0, mem), pcomp_acc(npcomp, 0, mem);
  for (std::uint32_t i = 0; i < pnode.size(); ++i) {
    if (a.accepting[pnode[i].second]) pcomp_acc[pcomp[i]] = true;
    for (std::uint32_t j : padj[i])
      if (pcomp[j] == pcomp[i]) pcomp_cycle[pcomp[i]] = true;
  }
  std::pmr::vector<char> comp_acc(ncomp, 0, mem);
  for (std::uint32_t i = 0; i < pnode.size(); ++i)
    if (pcomp_cycle[pcomp[i]] && pcomp_acc[pcomp[i]]) comp_acc[comp[pnode[i].first]] = true;
  std::pmr::vector<char> comp_cycle(ncomp, 0, mem);
  for (StateId p = 0; p < n; ++p)
    for (std::uint32_t t : dadj[p])
      if (comp[t] == comp[p]) comp_cycle[comp[p]] = true;
  // ---- useful states: those reaching an accepting component ----
  // Tarjan numbers components in reverse topological order.
  std::pmr::vector<char> useful_comp(ncomp, 0, mem);
  std::pmr::vector<std::pmr::vector<StateId>> members(ncomp, mem);
  for (StateId p = 0; p < n; ++p) members[comp[p]].push_back(p);
  for (int c = 0; c < ncomp; ++c) {
    bool u = comp_acc[c] && comp_cycle[c];
    for (StateId p : members[c])
      for (std::uint32_t t : dadj[p])
        if (comp[t] != c && useful_comp[comp[t]]) u = true;
    useful_comp[c] = u;
  }
  // Colors (DEK'07 §4): successors first, an accepting component takes the
  // largest even color not above its successors' minimum, a rejecting one
  // the largest odd; a transient component takes that minimum itself, so its
  // (irrelevant) acceptance matches what follows and Moore can merge it.
  const int top = 2 * ncomp + 2;
  std::pmr::vector<int> color(ncomp, top, mem);
  for (int c = 0; c < ncomp; ++c) {
    if (!useful_comp[c]) continue;
    int m = top;
    for (StateId p : members[c])
      for (std::uint32_t t : dadj[p])
        if (comp[t] != c && useful_comp[comp[t]]) m = std::min(m, color[comp[t]]);
    if (!comp_cycle[c])
      color[c] = m;
    else if (comp_acc[c])
      color[c] = m % 2 == 0 ? m : m - 1;
    else
      color[c] = m % 2 == 1 ? m : m - 1;
  }
  acc.assign(n, false);
  useful.assign(n, false);
  for (StateId p = 0; p < n; ++p) {
    acc[p] = color[comp[p]] % 2 == 0;
    useful[p] = useful_comp[comp[p]];
  }
}

/// Whether the quotient of Moore's partition beats `bound`: `num` classes
/// of the useful states (class c represented by rep[c]), an edge per class
/// and class of a useful successor of its representative (`succ(p, f)`
/// calls f on each successor of subset p).
template <class Succ>
bool beats(const WdbaBound& bound, std::size_t num, const std::vector<StateId>& rep,
           const std::vector<std::size_t>& cls, const std::vector<bool>& useful, Succ succ) {
  if (num != bound.states) return num < bound.states;
  std::size_t edges = 0;
  std::vector<std::size_t> last(num, SIZE_MAX);  // the class whose edge to it was counted
  for (std::size_t c = 0; c < num && edges < bound.edges; ++c)
    succ(rep[c], [&](StateId dst) {
      if (useful[dst] && last[cls[dst]] != c) {
        last[cls[dst]] = c;
        ++edges;
      }
    });
  return edges < bound.edges;
}

/// Whether the automaton `r` beats `bound` (states, then edges).
bool beats(const WdbaBound& bound, const Nba& r) {
  return r.num_states() < bound.states ||
         (r.num_states() == bound.states && r.num_edges() < bound.edges);
}

/// Dense ids of distinct vectors (the subsets of the subset construction,
/// the signatures of Moore's refinement), in order of first appearance:
/// a 64-bit hash of the vector, checked against the stored vector, with
/// colliding hashes probing on. The vectors are stored end to end in one
/// array (in `mem`): no allocation per vector.
template <class T>
class VectorIds {
 public:
  /// Ids stored in `mem`, for about `expected` vectors before the index grows.
  VectorIds(std::pmr::memory_resource* mem, std::size_t expected)
      : expected_(expected), ids_(expected), data_(mem), start_(1, 0, mem) {}

  /// The id of `v` (a contiguous range of T), and whether it is new (then a
  /// copy is stored).
  template <class Range>
  std::pair<std::uint32_t, bool> get(const Range& v) {
    std::uint64_t h = 0xCBF29CE484222325ull ^ v.size();
    for (const T& x : v) h = (h ^ static_cast<std::uint64_t>(x)) * 0x100000001B3ull;
    if (h == FlatMap<std::uint32_t>::kEmpty) h = 0;
    for (;; h = next_probe_key(h)) {
      auto [slot, fresh] = ids_.try_emplace(h, static_cast<std::uint32_t>(size()));
      if (fresh) {
        data_.insert(data_.end(), v.begin(), v.end());
        start_.push_back(static_cast<std::uint32_t>(data_.size()));
        return {*slot, true};
      }
      const std::span<const T> old = (*this)[*slot];
      if (std::equal(old.begin(), old.end(), v.begin(), v.end())) return {*slot, false};
    }
  }
  std::size_t size() const { return start_.size() - 1; }
  /// Forgets every vector (keeps the memory).
  void clear() {
    ids_.clear(expected_);
    data_.clear();
    start_.resize(1);
  }
  /// The stored vector of an id (valid until the next get()).
  std::span<const T> operator[](std::size_t id) const {
    return {data_.data() + start_[id], data_.data() + start_[id + 1]};
  }

 private:
  std::size_t expected_;
  FlatMap<std::uint32_t> ids_;
  std::pmr::vector<T> data_;
  std::pmr::vector<std::uint32_t> start_;  // vector i is data_[start_[i], start_[i+1])
};

/// minimize_wdba on explicit letter sets, when the guards of `a` depend on
/// at most LetterSpace::kMaxVars variables: the same subsets in the same
/// order, the same atoms, the same partition, hence the same automaton,
/// without building BDDs but for the result's guards. Returns nullopt when
/// not applicable, else minimize_wdba's answer.
std::optional<std::optional<Nba>> minimize_wdba_explicit(const Nba& a, std::size_t max_states,
                                                         const WdbaBound& bound) {
  Scratch scratch;
  std::pmr::memory_resource* mem = scratch.get();
  std::vector<bdd> guards;
  for (const auto& edges : a.out)
    for (const NbaEdge& e : edges) guards.push_back(e.guard);
  std::optional<LetterSpace> space = LetterSpace::of(guards, mem);
  if (!space) return std::nullopt;
  const unsigned words = space->words();
  std::pmr::vector<std::pmr::vector<LetterSet>> amask(a.num_states(), mem);
  for (StateId q = 0; q < a.num_states(); ++q)
    for (const NbaEdge& e : a.out[q]) amask[q].push_back(space->letters(e.guard));
  // ---- subset construction ----
  VectorIds<StateId> ids(mem, 2 * a.num_states() + 8);
  const VectorIds<StateId>& sets = ids;
  std::pmr::vector<std::pmr::vector<std::pair<StateId, LetterSet>>> dout(
      mem);  // sorted by destination
  std::pmr::deque<StateId> todo(mem);
  auto get = [&](const std::pmr::vector<StateId>& s) -> StateId {
    auto [id, fresh] = ids.get(s);
    if (fresh) {
      dout.emplace_back();
      todo.push_back(id);
    }
    return id;
  };
  const StateId initial = get(std::pmr::vector<StateId>({a.initial}, mem));
  // Buffers reused from subset to subset.
  std::pmr::vector<std::pair<StateId, const LetterSet*>> edges(mem);
  std::pmr::vector<LetterSet> atoms(mem), seen_guards(mem), next(mem);
  std::pmr::vector<StateId> succ(mem);
  while (!todo.empty()) {
    if (sets.size() > max_states) return std::optional<Nba>{};
    const StateId p = todo.front();
    todo.pop_front();
    edges.clear();
    for (StateId q : sets[p])
      for (std::size_t j = 0; j < a.out[q].size(); ++j)
        edges.emplace_back(a.out[q][j].dst, &amask[q][j]);
    atoms.clear();
    LetterSet any{};
    for (const auto& e : edges)
      for (unsigned w = 0; w < words; ++w) any[w] |= (*e.second)[w];
    if (!space->empty(any)) atoms.push_back(any);
    seen_guards.clear();
    for (const auto& e : edges) {
      const LetterSet& g = *e.second;
      if (std::find(seen_guards.begin(), seen_guards.end(), g) != seen_guards.end()) continue;
      seen_guards.push_back(g);
      next.clear();
      for (const LetterSet& at : atoms) {
        LetterSet in{}, out{};
        for (unsigned w = 0; w < words; ++w) {
          in[w] = at[w] & g[w];
          out[w] = at[w] & ~g[w];
        }
        if (!space->empty(in)) next.push_back(in);
        if (!space->empty(out)) next.push_back(out);
      }
      atoms.swap(next);
    }
    for (const LetterSet& at : atoms) {
      succ.clear();
      for (const auto& e : edges)
        if (space->intersects(*e.second, at)) succ.push_back(e.first);
      std::sort(succ.begin(), succ.end());
      succ.erase(std::unique(succ.begin(), succ.end()), succ.end());
      const StateId t = get(succ);
      auto& es = dout[p];
      auto it = std::lower_bound(es.begin(), es.end(), t,
                                 [](const auto& e, StateId d) { return e.first < d; });
      if (it != es.end() && it->first == t)
        for (unsigned w = 0; w < words; ++w) it->second[w] |= at[w];
      else
        es.insert(it, {t, at});
    }
  }
  const std::size_t n = sets.size();
  Adj dadj(n, mem);
  for (StateId p = 0; p < n; ++p)
    for (const auto& e : dout[p]) dadj[p].push_back(e.first);
  std::vector<bool> acc, useful;
  weak_colors(
      dadj, sets, a,
      [&](StateId p, std::size_t k, StateId q, std::size_t j) {
        return space->intersects(dout[p][k].second, amask[q][j]);
      },
      acc, useful, mem);
  if (!useful[initial]) {
    Nba empty;
    empty.aps = a.aps;
    empty.add_state(false);
    if (!beats(bound, empty)) return std::optional<Nba>{};
    return std::optional<Nba>(std::move(empty));
  }
  // ---- Moore minimization: per letter, the class of the successor ----
  std::vector<std::size_t> cls(n, 0);
  std::size_t num = 0;
  {
    int first_acc = -1, first_rej = -1;
    for (StateId p = 0; p < n; ++p) {
      if (!useful[p]) continue;
      int& slot = acc[p] ? first_acc : first_rej;
      if (slot < 0) slot = static_cast<int>(num++);
      cls[p] = static_cast<std::size_t>(slot);
    }
  }
  const unsigned letters = space->num_letters();
  std::vector<std::size_t> ncls(n, 0);
  std::vector<std::int32_t> sig(letters + 1);
  // On the heap (the signatures of one round take states x letters words),
  // reused from round to round.
  VectorIds<std::int32_t> of_sig(std::pmr::new_delete_resource(), n);
  for (;;) {
    of_sig.clear();
    for (StateId p = 0; p < n; ++p) {
      if (!useful[p]) continue;
      std::fill(sig.begin(), sig.end(), -1);
      sig[letters] = acc[p] ? 1 : 0;
      for (const auto& [dst, m] : dout[p]) {
        if (!useful[dst]) continue;
        for (unsigned w = 0; w < words; ++w)
          for (std::uint64_t bits = m[w]; bits != 0; bits &= bits - 1)
            sig[64 * w + static_cast<unsigned>(__builtin_ctzll(bits))] =
                static_cast<std::int32_t>(cls[dst]);
      }
      ncls[p] = of_sig.get(sig).first;
    }
    const std::size_t nnum = of_sig.size();
    // Refinement only splits classes: the quotient has at least nnum states.
    if (nnum > bound.states) return std::optional<Nba>{};
    const bool stable = nnum == num;
    cls.swap(ncls);
    num = nnum;
    if (stable) break;
  }
  std::vector<StateId> rep(num, UINT32_MAX);
  for (StateId p = 0; p < n; ++p)
    if (useful[p] && rep[cls[p]] == UINT32_MAX) rep[cls[p]] = p;
  if (!beats(bound, num, rep, cls, useful, [&](StateId p, auto f) {
        for (const auto& e : dout[p]) f(e.first);
      }))
    return std::optional<Nba>{};
  Nba r;
  r.aps = a.aps;
  for (std::size_t c = 0; c < num; ++c) r.add_state(acc[rep[c]]);
  r.initial = static_cast<StateId>(cls[initial]);
  for (std::size_t c = 0; c < num; ++c)
    for (const auto& [dst, m] : dout[rep[c]])
      if (useful[dst])
        r.add_edge(static_cast<StateId>(c), static_cast<StateId>(cls[dst]), space->to_bdd(m));
  return std::optional<Nba>(std::move(r));
}

}  // namespace

std::optional<Nba> minimize_wdba(const Nba& a, std::size_t max_states, WdbaBound smaller_than) {
  ensure_bdd_init();
  if (auto r = minimize_wdba_explicit(a, max_states, smaller_than)) return std::move(*r);
  // ---- subset construction ----
  std::map<std::vector<StateId>, StateId> id;
  std::vector<std::vector<StateId>> sets;
  Nba d;
  d.aps = a.aps;
  std::deque<StateId> todo;
  auto get = [&](std::vector<StateId> s) -> StateId {
    auto [it, fresh] = id.emplace(s, 0);
    if (fresh) {
      it->second = d.add_state(false);
      sets.push_back(std::move(s));
      todo.push_back(it->second);
    }
    return it->second;
  };
  d.initial = get({a.initial});
  while (!todo.empty()) {
    if (sets.size() > max_states) return std::nullopt;
    StateId p = todo.front();
    todo.pop_front();
    std::vector<const NbaEdge*> edges;
    for (StateId q : sets[p])
      for (const NbaEdge& e : a.out[q]) edges.push_back(&e);
    // Atoms of the letter space induced by the guards.
    std::vector<bdd> atoms;
    bdd any = bddfalse;
    for (const NbaEdge* e : edges) any |= e->guard;
    if (any != bddfalse) atoms.push_back(any);
    std::vector<int> seen_guards;
    for (const NbaEdge* e : edges) {
      if (std::find(seen_guards.begin(), seen_guards.end(), e->guard.id()) != seen_guards.end())
        continue;
      seen_guards.push_back(e->guard.id());
      std::vector<bdd> next;
      for (const bdd& at : atoms) {
        bdd in = at & e->guard, out = at - e->guard;
        if (in != bddfalse) next.push_back(in);
        if (out != bddfalse) next.push_back(out);
      }
      atoms = std::move(next);
    }
    for (const bdd& at : atoms) {
      std::vector<StateId> succ;
      for (const NbaEdge* e : edges)
        if ((e->guard & at) != bddfalse) succ.push_back(e->dst);
      std::sort(succ.begin(), succ.end());
      succ.erase(std::unique(succ.begin(), succ.end()), succ.end());
      StateId t = get(std::move(succ));
      d.add_edge(p, t, at);
    }
  }
  const std::size_t n = d.num_states();
  // ---- weak acceptance ----
  Scratch scratch;
  Adj dadj(n, scratch.get());
  for (StateId p = 0; p < n; ++p)
    for (const NbaEdge& e : d.out[p]) dadj[p].push_back(e.dst);
  std::vector<bool> acc, useful;
  weak_colors(
      dadj, sets, a,
      [&](StateId p, std::size_t k, StateId q, std::size_t j) {
        return (a.out[q][j].guard & d.out[p][k].guard) != bddfalse;
      },
      acc, useful, scratch.get());
  if (!useful[d.initial]) {
    Nba empty;
    empty.aps = a.aps;
    empty.add_state(false);
    if (!beats(smaller_than, empty)) return std::nullopt;
    return empty;
  }
  // ---- Moore minimization (signature refinement) ----
  const int base = bdd_num_ap_vars();
  std::vector<std::size_t> cls(n, 0);
  std::size_t num = 0;
  {
    int first_acc = -1, first_rej = -1;
    for (StateId p = 0; p < n; ++p) {
      if (!useful[p]) continue;
      int& slot = acc[p] ? first_acc : first_rej;
      if (slot < 0) slot = static_cast<int>(num++);
      cls[p] = static_cast<std::size_t>(slot);
    }
  }
  for (;;) {
    int want = base + static_cast<int>(num) + 1;
    if (want > bdd_varnum()) bdd_extvarnum(std::max(want - bdd_varnum(), bdd_varnum() / 2 + 16));
    std::unordered_map<int, std::size_t> of_sig;
    std::vector<std::size_t> ncls(n, 0);
    std::vector<bdd> keep;  // holds the signatures alive
    for (StateId p = 0; p < n; ++p) {
      if (!useful[p]) continue;
      bdd sig = acc[p] ? bdd_ithvar(base) : bdd_nithvar(base);
      bdd edges = bddfalse;
      for (const NbaEdge& e : d.out[p])
        if (useful[e.dst]) edges |= e.guard & bdd_ithvar(base + 1 + static_cast<int>(cls[e.dst]));
      sig &= edges;  // never false: a useful state has a useful successor
      keep.push_back(sig);
      auto [it, fresh] = of_sig.emplace(sig.id(), of_sig.size());
      ncls[p] = it->second;
    }
    std::size_t nnum = of_sig.size();
    // Refinement only splits classes: the quotient has at least nnum states.
    if (nnum > smaller_than.states) return std::nullopt;
    bool stable = nnum == num;
    cls = std::move(ncls);
    num = nnum;
    if (stable) break;
  }
  Nba r;
  r.aps = a.aps;
  std::vector<StateId> rep(num, UINT32_MAX);
  for (StateId p = 0; p < n; ++p)
    if (useful[p] && rep[cls[p]] == UINT32_MAX) rep[cls[p]] = p;
  for (std::size_t c = 0; c < num; ++c) r.add_state(acc[rep[c]]);
  r.initial = static_cast<StateId>(cls[d.initial]);
  for (std::size_t c = 0; c < num; ++c)
    for (const NbaEdge& e : d.out[rep[c]])
      if (useful[e.dst])
        r.add_edge(static_cast<StateId>(c), static_cast<StateId>(cls[e.dst]), e.guard);
  if (!beats(smaller_than, r)) return std::nullopt;
  return r;
}

bool intersection_empty(const Nba& a, const Nba& b) {
  Tgba p;
  p.num_sets = 2;
  std::map<std::pair<StateId, StateId>, StateId> id;
  std::vector<std::pair<StateId, StateId>> of;
  std::deque<StateId> todo;
  auto get = [&](StateId x, StateId y) {
    auto [it, fresh] = id.emplace(std::make_pair(x, y), 0);
    if (fresh) {
      it->second = p.add_state();
      of.emplace_back(x, y);
      todo.push_back(it->second);
    }
    return it->second;
  };
  p.initial = get(a.initial, b.initial);
  while (!todo.empty()) {
    StateId s = todo.front();
    todo.pop_front();
    auto [x, y] = of[s];
    Marks m = (a.accepting[x] ? 1 : 0) | (b.accepting[y] ? 2 : 0);
    for (const NbaEdge& ea : a.out[x])
      for (const NbaEdge& eb : b.out[y]) {
        bdd g = ea.guard & eb.guard;
        if (g != bddfalse) p.add_edge(s, get(ea.dst, eb.dst), g, m);
      }
  }
  SccInfo info = compute_sccs(p);
  for (int c = 0; c < info.count; ++c)
    if (info.has_cycle[c] && info.marks[c] == 3) return false;
  return true;
}

Nba complement_weak_dba(const Nba& d) {
  Nba c = d;
  StateId sink = c.add_state(false);
  for (StateId s = 0; s < d.num_states(); ++s) {
    bdd covered = bddfalse;
    for (const NbaEdge& e : d.out[s]) covered |= e.guard;
    if (covered != bddtrue) c.add_edge(s, sink, !covered);
  }
  c.add_edge(sink, sink, bddtrue);
  for (StateId s = 0; s < c.num_states(); ++s) c.accepting[s] = !c.accepting[s];
  if (!c.names.empty()) c.names.resize(c.num_states());
  return c;
}

}  // namespace vrpc::automata
