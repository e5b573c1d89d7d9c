#include "compiler/automata/wdba.h"

#include <algorithm>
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

/// A graph in compressed rows: the successors of node i are
/// dst[first[i]] .. dst[first[i + 1] - 1]. Built row after row: push the
/// successors of a node, then end_row().
struct Csr {
  explicit Csr(std::pmr::memory_resource* mem) : first(1, 0, mem), dst(mem) {}
  std::pmr::vector<std::uint32_t> first, dst;

  std::size_t size() const { return first.size() - 1; }
  std::span<const std::uint32_t> row(std::size_t i) const {
    return {dst.data() + first[i], dst.data() + first[i + 1]};
  }
  void end_row() { first.push_back(static_cast<std::uint32_t>(dst.size())); }
};

/// Tarjan SCCs over every node of `g` (iterative); returns the component
/// of each node, components numbered in reverse topological order.
/// Temporaries and result in `mem`.
std::pmr::vector<int> scc_all(const Csr& g, int& count, std::pmr::memory_resource* mem) {
  const std::size_t n = g.size();
  std::pmr::vector<int> index(n, -1, mem), low(n, 0, mem), comp(n, -1, mem);
  std::pmr::vector<char> on(n, 0, mem);
  std::pmr::vector<std::uint32_t> stack(mem);
  // The nodes being explored, each with the position of its next edge in g.dst.
  std::pmr::vector<std::pair<std::uint32_t, std::uint32_t>> call(mem);
  int counter = 0;
  count = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    auto push = [&](std::uint32_t s) {
      index[s] = low[s] = counter++;
      stack.push_back(s);
      on[s] = true;
      call.emplace_back(s, g.first[s]);
    };
    push(root);
    while (!call.empty()) {
      auto& [s, next] = call.back();
      if (next < g.first[s + 1]) {
        std::uint32_t d = g.dst[next++];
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

/// Weak acceptance, usefulness and colours of a subset automaton: row p of
/// `dadj` lists the successors of subset p (one per edge), row p of `sets`
/// the states of `a` in it (sorted), and `meets(p, k, q, j)` says whether
/// edge k of subset p and edge j of state q of `a` share a letter. Sets
/// acc[p] (weak acceptance of p's component) and useful[p] (whether p
/// reaches an accepting component).
template <class Meets>
void weak_colors(const Csr& dadj, const Csr& sets, const Nba& a, Meets meets,
                 std::pmr::vector<char>& acc, std::pmr::vector<char>& useful,
                 std::pmr::memory_resource* mem) {
  const std::size_t n = dadj.size();
  int ncomp = 0;
  std::pmr::vector<int> comp = scc_all(dadj, ncomp, mem);
  // Product nodes (subset, state of a) inside each component: node
  // (p, sets.dst[i]) is node i, the rows of `sets` being end to end.
  Csr padj(mem);
  for (StateId p = 0; p < n; ++p)
    for (StateId q : sets.row(p)) {
      const auto succ = dadj.row(p);
      for (std::size_t k = 0; k < succ.size(); ++k) {
        const StateId dst = succ[k];
        if (comp[dst] != comp[p]) continue;
        const auto set = sets.row(dst);
        for (std::size_t j = 0; j < a.out[q].size(); ++j)
          if (meets(p, k, q, j)) {
            auto it = std::lower_bound(set.begin(), set.end(), a.out[q][j].dst);
            if (it != set.end() && *it == a.out[q][j].dst)
              padj.dst.push_back(sets.first[dst] + static_cast<std::uint32_t>(it - set.begin()));
          }
      }
      padj.end_row();
    }
  int npcomp = 0;
  std::pmr::vector<int> pcomp = scc_all(padj, npcomp, mem);
  std::pmr::vector<char> pcomp_cycle(npcomp, 0, mem), pcomp_acc(npcomp, 0, mem);
  for (std::uint32_t i = 0; i < padj.size(); ++i) {
    if (a.accepting[sets.dst[i]]) pcomp_acc[pcomp[i]] = true;
    for (std::uint32_t j : padj.row(i))
      if (pcomp[j] == pcomp[i]) pcomp_cycle[pcomp[i]] = true;
  }
  std::pmr::vector<char> comp_acc(ncomp, 0, mem);
  for (StateId p = 0; p < n; ++p)
    for (std::uint32_t i = sets.first[p]; i < sets.first[p + 1]; ++i)
      if (pcomp_cycle[pcomp[i]] && pcomp_acc[pcomp[i]]) comp_acc[comp[p]] = true;
  std::pmr::vector<char> comp_cycle(ncomp, 0, mem);
  for (StateId p = 0; p < n; ++p)
    for (std::uint32_t t : dadj.row(p))
      if (comp[t] == comp[p]) comp_cycle[comp[p]] = true;
  // The members of each component (counting sort): row c of `members`.
  Csr members(mem);
  members.first.assign(ncomp + 1, 0);
  for (StateId p = 0; p < n; ++p) ++members.first[comp[p] + 1];
  for (int c = 0; c < ncomp; ++c) members.first[c + 1] += members.first[c];
  members.dst.resize(n);
  {
    std::pmr::vector<std::uint32_t> fill(members.first.begin(), members.first.end() - 1, mem);
    for (StateId p = 0; p < n; ++p) members.dst[fill[comp[p]]++] = p;
  }
  // ---- useful states: those reaching an accepting component ----
  // Tarjan numbers components in reverse topological order.
  std::pmr::vector<char> useful_comp(ncomp, 0, mem);
  for (int c = 0; c < ncomp; ++c) {
    bool u = comp_acc[c] && comp_cycle[c];
    for (StateId p : members.row(c))
      for (std::uint32_t t : dadj.row(p))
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
    for (StateId p : members.row(c))
      for (std::uint32_t t : dadj.row(p))
        if (comp[t] != c && useful_comp[comp[t]]) m = std::min(m, color[comp[t]]);
    if (!comp_cycle[c])
      color[c] = m;
    else if (comp_acc[c])
      color[c] = m % 2 == 0 ? m : m - 1;
    else
      color[c] = m % 2 == 1 ? m : m - 1;
  }
  acc.assign(n, 0);
  useful.assign(n, 0);
  for (StateId p = 0; p < n; ++p) {
    acc[p] = color[comp[p]] % 2 == 0;
    useful[p] = useful_comp[comp[p]];
  }
}

/// Whether the quotient of Moore's partition beats `bound`: `num` classes
/// of the useful states (class c represented by rep[c]), an edge per class
/// and class of a useful successor of its representative (row p of `succ`).
bool beats(const WdbaBound& bound, std::size_t num, const std::pmr::vector<StateId>& rep,
           const std::pmr::vector<std::uint32_t>& cls, const std::pmr::vector<char>& useful,
           const Csr& succ) {
  if (num != bound.states) return num < bound.states;
  std::size_t edges = 0;
  std::vector<std::size_t> last(num, SIZE_MAX);  // the class whose edge to it was counted
  for (std::size_t c = 0; c < num && edges < bound.edges; ++c)
    for (StateId dst : succ.row(rep[c]))
      if (useful[dst] && last[cls[dst]] != c) {
        last[cls[dst]] = c;
        ++edges;
      }
  return edges < bound.edges;
}

/// Whether the automaton `r` beats `bound` (states, then edges).
bool beats(const WdbaBound& bound, const Nba& r) {
  return r.num_states() < bound.states ||
         (r.num_states() == bound.states && r.num_edges() < bound.edges);
}

/// Dense ids of distinct word strings (the subsets of the subset
/// construction as bit sets, the signatures of Moore's refinement), in order
/// of first appearance: a 64-bit hash of the string, checked against the
/// stored string, with colliding hashes probing on. The strings are stored
/// end to end in one array (in `mem`): no allocation per string.
class StringIds {
 public:
  /// Ids stored in `mem`, for about `expected` strings before the index grows.
  StringIds(std::pmr::memory_resource* mem, std::size_t expected)
      : expected_(expected), ids_(expected), data_(mem), start_(1, 0, mem) {}

  /// The id of `v`, and whether it is new (then a copy is stored).
  std::pair<std::uint32_t, bool> get(std::span<const std::uint32_t> v) {
    std::uint64_t h = 0xCBF29CE484222325ull ^ v.size();
    for (std::uint32_t x : v) h = (h ^ x) * 0x100000001B3ull;
    if (h == FlatMap<std::uint32_t>::kEmpty) h = 0;
    for (;; h = next_probe_key(h)) {
      auto [slot, fresh] = ids_.try_emplace(h, static_cast<std::uint32_t>(size()));
      if (fresh) {
        data_.insert(data_.end(), v.begin(), v.end());
        start_.push_back(static_cast<std::uint32_t>(data_.size()));
        return {*slot, true};
      }
      const std::span<const std::uint32_t> old = (*this)[*slot];
      if (std::equal(old.begin(), old.end(), v.begin(), v.end())) return {*slot, false};
    }
  }
  std::size_t size() const { return start_.size() - 1; }
  /// Forgets every string (keeps the memory).
  void clear() {
    ids_.clear(expected_);
    data_.clear();
    start_.resize(1);
  }
  /// The stored string of an id (valid until the next get()).
  std::span<const std::uint32_t> operator[](std::size_t id) const {
    return {data_.data() + start_[id], data_.data() + start_[id + 1]};
  }

 private:
  std::size_t expected_;
  FlatMap<std::uint32_t> ids_;
  std::pmr::vector<std::uint32_t> data_;
  std::pmr::vector<std::uint32_t> start_;  // string i is data_[start_[i], start_[i+1])
};

/// The partition Moore's refinement starts from: the useful accepting
/// states in one class, the useful rejecting ones in another (numbered in
/// order of first appearance); cls[p] = 0 for the others. Returns the number
/// of classes.
template <class Classes>
std::size_t initial_classes(const std::pmr::vector<char>& acc, const std::pmr::vector<char>& useful,
                            Classes& cls) {
  cls.assign(acc.size(), 0);
  std::size_t num = 0;
  int first_acc = -1, first_rej = -1;
  for (StateId p = 0; p < acc.size(); ++p) {
    if (!useful[p]) continue;
    int& slot = acc[p] ? first_acc : first_rej;
    if (slot < 0) slot = static_cast<int>(num++);
    cls[p] = static_cast<typename Classes::value_type>(slot);
  }
  return num;
}

/// Moore's partition of the useful states of a weak DBA: the classes in
/// cls[p] (0 .. the returned count - 1, in order of first appearance),
/// refined from {accepting, rejecting} by `signature(p, cls, sig)` (which
/// fills sig, of size `sig_size`, from the classes of p's successors) until
/// stable. Returns 0 as soon as there are more than `max_classes` classes
/// (refinement only splits them).
template <class Signature>
std::size_t moore(const std::pmr::vector<char>& acc, const std::pmr::vector<char>& useful,
                  std::size_t sig_size, std::size_t max_classes, Signature signature,
                  std::pmr::vector<std::uint32_t>& cls, std::pmr::memory_resource* mem) {
  const std::size_t n = acc.size();
  std::size_t num = initial_classes(acc, useful, cls);
  std::pmr::vector<std::uint32_t> ncls(n, 0, mem), sig(sig_size, 0, mem);
  // On the heap (the signatures of one round take states x sig_size words),
  // reused from round to round.
  StringIds of_sig(std::pmr::new_delete_resource(), n);
  for (;;) {
    of_sig.clear();
    for (StateId p = 0; p < n; ++p) {
      if (!useful[p]) continue;
      signature(p, cls, sig);
      ncls[p] = of_sig.get(sig).first;
    }
    const std::size_t nnum = of_sig.size();
    if (nnum > max_classes) return 0;
    const bool stable = nnum == num;
    cls.swap(ncls);
    num = nnum;
    if (stable) return num;
  }
}

/// The letters of the edges of `a`, in `mem`: the letter space of its guards
/// (none when they depend on more than LetterSpace::kMaxVars variables),
/// where the edges of each state start (edge j of q is number first[q] + j),
/// and the letters of each edge.
struct EdgeLetters {
  std::pmr::vector<std::uint32_t> first;
  std::optional<LetterSpace> space;
  std::pmr::vector<LetterSet> letters;
};

EdgeLetters edge_letters(const Nba& a, std::pmr::memory_resource* mem) {
  EdgeLetters r{std::pmr::vector<std::uint32_t>(a.num_states() + 1, 0, mem), std::nullopt,
                std::pmr::vector<LetterSet>(mem)};
  std::pmr::vector<int> guards(mem);
  for (StateId q = 0; q < a.num_states(); ++q) {
    r.first[q + 1] = r.first[q] + static_cast<std::uint32_t>(a.out[q].size());
    for (const NbaEdge& e : a.out[q]) guards.push_back(e.guard.id());
  }
  r.space = LetterSpace::of_roots(guards, mem);
  if (!r.space) return r;
  r.letters.reserve(guards.size());
  for (const auto& edges : a.out)
    for (const NbaEdge& e : edges) r.letters.push_back(r.space->letters(e.guard));
  return r;
}

/// minimize_wdba on explicit letter sets, when the guards of `a` depend on
/// at most LetterSpace::kMaxVars variables: the same subsets in the same
/// order, the same atoms, the same partition, hence the same automaton,
/// without building BDDs but for the result's guards. Returns nullopt when
/// not applicable, else minimize_wdba's answer.
std::optional<std::optional<Nba>> minimize_wdba_explicit(const Nba& a, std::size_t max_states,
                                                         const WdbaBound& bound) {
  Scratch scratch;
  std::pmr::memory_resource* mem = scratch.get();
  EdgeLetters el = edge_letters(a, mem);
  if (!el.space) return std::nullopt;
  std::optional<LetterSpace>& space = el.space;
  const std::pmr::vector<std::uint32_t>& efirst = el.first;
  const std::pmr::vector<LetterSet>& amask = el.letters;
  const unsigned words = space->words();
  // ---- subset construction ----
  // Subsets as bit sets of `sw` 32-bit words, numbered in order of
  // discovery, which is also the (breadth-first) order of their expansion.
  const std::size_t sw = (a.num_states() + 31) / 32;
  StringIds sets(mem, 2 * a.num_states() + 8);
  std::pmr::vector<std::uint32_t> bits(sw, 0, mem);
  bits[a.initial / 32] = std::uint32_t{1} << a.initial % 32;
  const StateId initial = sets.get(bits).first;
  // The edges of the subsets, subset after subset, each subset's sorted by
  // destination: row p of `dadj`, their letters in dlet.
  Csr dadj(mem);
  std::pmr::vector<LetterSet> dlet(mem);
  // Buffers reused from subset to subset.
  std::pmr::vector<std::pair<StateId, const LetterSet*>> edges(mem);
  std::pmr::vector<LetterSet> atoms(mem), seen_guards(mem), next(mem);
  for (StateId p = 0; p < sets.size(); ++p) {
    if (sets.size() > max_states) return std::optional<Nba>{};
    edges.clear();
    const auto set = sets[p];
    for (std::size_t w = 0; w < sw; ++w)
      for (std::uint32_t m = set[w]; m != 0; m &= m - 1) {
        const auto q = static_cast<StateId>(32 * w + static_cast<unsigned>(__builtin_ctz(m)));
        for (std::size_t j = 0; j < a.out[q].size(); ++j)
          edges.emplace_back(a.out[q][j].dst, &amask[efirst[q] + j]);
      }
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
    const std::uint32_t row = dadj.first.back();
    for (const LetterSet& at : atoms) {
      std::fill(bits.begin(), bits.end(), 0);
      for (const auto& e : edges)
        if (space->intersects(*e.second, at)) bits[e.first / 32] |= std::uint32_t{1} << e.first % 32;
      const StateId t = sets.get(bits).first;
      // Into the row, kept sorted by destination; atoms to one destination
      // are joined.
      std::uint32_t i = row;
      while (i < dadj.dst.size() && dadj.dst[i] < t) ++i;
      if (i < dadj.dst.size() && dadj.dst[i] == t) {
        for (unsigned w = 0; w < words; ++w) dlet[i][w] |= at[w];
        continue;
      }
      dadj.dst.insert(dadj.dst.begin() + i, t);
      dlet.insert(dlet.begin() + i, at);
    }
    dadj.end_row();
  }
  const std::size_t n = sets.size();
  // The states of each subset, as sorted rows.
  Csr states(mem);
  for (StateId p = 0; p < n; ++p) {
    const auto set = sets[p];
    for (std::size_t w = 0; w < sw; ++w)
      for (std::uint32_t m = set[w]; m != 0; m &= m - 1)
        states.dst.push_back(static_cast<StateId>(32 * w + static_cast<unsigned>(__builtin_ctz(m))));
    states.end_row();
  }
  std::pmr::vector<char> acc(mem), useful(mem);
  weak_colors(
      dadj, states, a,
      [&](StateId p, std::size_t k, StateId q, std::size_t j) {
        return space->intersects(dlet[dadj.first[p] + k], amask[efirst[q] + j]);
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
  const unsigned letters = space->num_letters();
  std::pmr::vector<std::uint32_t> cls(mem);
  const std::size_t num = moore(
      acc, useful, letters + 1, bound.states,
      [&](StateId p, const std::pmr::vector<std::uint32_t>& c, std::pmr::vector<std::uint32_t>& sig) {
        std::fill(sig.begin(), sig.end(), UINT32_MAX);
        sig[letters] = acc[p] ? 1 : 0;
        for (std::uint32_t i = dadj.first[p]; i < dadj.first[p + 1]; ++i) {
          if (!useful[dadj.dst[i]]) continue;
          for (unsigned w = 0; w < words; ++w)
            for (std::uint64_t b = dlet[i][w]; b != 0; b &= b - 1)
              sig[64 * w + static_cast<unsigned>(__builtin_ctzll(b))] = c[dadj.dst[i]];
        }
      },
      cls, mem);
  if (num == 0) return std::optional<Nba>{};
  std::pmr::vector<StateId> rep(num, UINT32_MAX, mem);
  for (StateId p = 0; p < n; ++p)
    if (useful[p] && rep[cls[p]] == UINT32_MAX) rep[cls[p]] = p;
  if (!beats(bound, num, rep, cls, useful, dadj)) return std::optional<Nba>{};
  Nba r;
  r.aps = a.aps;
  for (std::size_t c = 0; c < num; ++c) r.add_state(acc[rep[c]]);
  r.initial = cls[initial];
  for (std::size_t c = 0; c < num; ++c)
    for (std::uint32_t i = dadj.first[rep[c]]; i < dadj.first[rep[c] + 1]; ++i)
      if (useful[dadj.dst[i]]) r.add_edge(static_cast<StateId>(c), cls[dadj.dst[i]], space->to_bdd(dlet[i]));
  return std::optional<Nba>(std::move(r));
}

/// minimize_wdba for small automata: at most 64 states, guards over at most
/// 6 variables (64 letters), at most 64 subsets and 64 (subset, state)
/// pairs. The explicit path's construction with a subset, a set of letters
/// and a set of subsets each in one machine word: the subset automaton as a
/// table (subset, letter) -> subset, strongly connected components from
/// transitive closures instead of Tarjan's algorithm, every array in the
/// scratch buffer. The same subsets in the same order, the same colours, the
/// same partition, hence the same automaton. Its reason is the cost of the
/// first WDBA attempt of a process, which is that of the code and memory it
/// touches for the first time: about a sixth of the explicit path's new code
/// lines, and no page fault (docs/BENCHMARKS.md). Returns nullopt when not
/// applicable, else minimize_wdba's answer.
std::optional<std::optional<Nba>> minimize_wdba_small(const Nba& a, std::size_t max_states,
                                                      const WdbaBound& bound) {
  constexpr unsigned kMax = 64;
  constexpr std::uint8_t kNone = 0xFF;
  const std::size_t nq = a.num_states();
  if (nq > kMax) return std::nullopt;
  Scratch scratch;
  std::pmr::memory_resource* mem = scratch.get();
  EdgeLetters el = edge_letters(a, mem);
  if (!el.space || el.space->num_letters() > kMax) return std::nullopt;
  std::optional<LetterSpace>& space = el.space;
  const std::pmr::vector<std::uint32_t>& efirst = el.first;
  const unsigned nl = space->num_letters();
  std::pmr::vector<std::uint64_t> amask(mem);  // the letters of each edge: one word
  amask.reserve(el.letters.size());
  for (const LetterSet& l : el.letters) amask.push_back(l[0]);
  auto bit = [](unsigned i) { return std::uint64_t{1} << i; };
  auto low = [](std::uint64_t m) { return static_cast<unsigned>(__builtin_ctzll(m)); };
  // The working arrays, in the scratch buffer (a frame of this size on the
  // stack would reach pages it has never touched: two page faults).
  struct Work {
    std::uint64_t set[kMax];         // the subsets, in order of discovery
    std::uint8_t delta[kMax][kMax];  // delta[p][l]: the subset after p on letter l, or kNone
    std::uint64_t atoms[2][kMax];
    std::uint64_t reach[kMax];  // subsets reachable in one step or more
    std::uint64_t comp[kMax];   // the subsets of p's component
    unsigned base[kMax + 1];
    std::uint64_t preach[kMax];
    int color[kMax];
    unsigned rep[kMax];
    std::uint64_t hash[kMax];
    std::uint64_t by[kMax];
  };
  Work& w = *static_cast<Work*>(mem->allocate(sizeof(Work), alignof(Work)));
  auto& set = w.set;
  auto& delta = w.delta;
  // ---- subset construction ----
  unsigned n = 1;
  set[0] = bit(a.initial);
  for (unsigned p = 0; p < n; ++p) {
    if (n > max_states) return std::optional<Nba>{};
    // The atoms of the subset's guards in the explicit path's order: the
    // union of the guards, split by each guard in edge order (a guard met
    // again splits nothing).
    auto& buf = w.atoms;
    std::uint64_t* atoms = buf[0];
    unsigned count = 0;
    std::uint64_t any = 0;
    for (std::uint64_t m = set[p]; m != 0; m &= m - 1)
      for (std::uint32_t e = efirst[low(m)]; e < efirst[low(m) + 1]; ++e) any |= amask[e];
    if (any != 0) atoms[count++] = any;
    for (std::uint64_t m = set[p]; m != 0; m &= m - 1)
      for (std::uint32_t e = efirst[low(m)]; e < efirst[low(m) + 1]; ++e) {
        std::uint64_t* next = atoms == buf[0] ? buf[1] : buf[0];
        unsigned k = 0;
        for (unsigned i = 0; i < count; ++i) {
          if (atoms[i] & amask[e]) next[k++] = atoms[i] & amask[e];
          if (atoms[i] & ~amask[e]) next[k++] = atoms[i] & ~amask[e];
        }
        atoms = next;
        count = k;
      }
    std::fill(delta[p], delta[p] + nl, kNone);
    for (unsigned i = 0; i < count; ++i) {
      std::uint64_t t = 0;
      for (std::uint64_t m = set[p]; m != 0; m &= m - 1) {
        const StateId q = low(m);
        for (std::uint32_t j = 0; j < a.out[q].size(); ++j)
          if (amask[efirst[q] + j] & atoms[i]) t |= bit(a.out[q][j].dst);
      }
      unsigned id = 0;
      while (id < n && set[id] != t) ++id;
      if (id == n) {
        if (n == kMax) return std::nullopt;
        set[n++] = t;
      }
      for (std::uint64_t l = atoms[i]; l != 0; l &= l - 1)
        delta[p][low(l)] = static_cast<std::uint8_t>(id);
    }
  }
  // ---- components of the subset automaton ----
  auto& reach = w.reach;
  auto& comp = w.comp;
  for (unsigned p = 0; p < n; ++p) {
    reach[p] = 0;
    for (unsigned l = 0; l < nl; ++l)
      if (delta[p][l] != kNone) reach[p] |= bit(delta[p][l]);
  }
  for (unsigned k = 0; k < n; ++k)
    for (unsigned p = 0; p < n; ++p)
      if (reach[p] & bit(k)) reach[p] |= reach[k];
  for (unsigned p = 0; p < n; ++p) {
    comp[p] = bit(p);
    for (std::uint64_t m = reach[p]; m != 0; m &= m - 1)
      if (reach[low(m)] & bit(p)) comp[p] |= bit(low(m));
  }
  // ---- weak acceptance: a component is accepting when its product with a
  // has a cycle through an accepting state of a. Product node (p, q) is
  // number base[p] + (rank of q in set[p]).
  auto& base = w.base;
  base[0] = 0;
  for (unsigned p = 0; p < n; ++p) base[p + 1] = base[p] + __builtin_popcountll(set[p]);
  if (base[n] > kMax) return std::nullopt;
  auto node = [&](unsigned p, StateId q) {
    return base[p] + static_cast<unsigned>(__builtin_popcountll(set[p] & (bit(q) - 1)));
  };
  auto& preach = w.preach;
  for (unsigned p = 0; p < n; ++p)
    for (std::uint64_t m = set[p]; m != 0; m &= m - 1) {
      const StateId q = low(m);
      std::uint64_t r = 0;
      for (std::uint32_t j = 0; j < a.out[q].size(); ++j)
        for (std::uint64_t l = amask[efirst[q] + j]; l != 0; l &= l - 1) {
          const unsigned d = delta[p][low(l)];
          if (comp[p] & bit(d)) r |= bit(node(d, a.out[q][j].dst));
        }
      preach[node(p, q)] = r;
    }
  for (unsigned k = 0; k < base[n]; ++k)
    for (unsigned i = 0; i < base[n]; ++i)
      if (preach[i] & bit(k)) preach[i] |= preach[k];
  std::uint64_t accepting = 0;  // the subsets of accepting components
  for (unsigned p = 0; p < n; ++p)
    for (std::uint64_t m = set[p]; m != 0; m &= m - 1)
      if (a.accepting[low(m)] && (preach[node(p, low(m))] & bit(node(p, low(m)))))
        accepting |= comp[p];
  // ---- usefulness and colours (as weak_colors), successors first: along
  // an edge between components, the subsets reachable from a subset or equal
  // to it only decrease.
  auto& color = w.color;
  std::pmr::vector<char> acc(n, 0, mem), useful(n, 0, mem);
  constexpr int kTop = 2 * kMax + 2;
  std::uint64_t done = 0;
  for (unsigned size = 1; size <= n; ++size)
    for (unsigned p = 0; p < n; ++p) {
      if ((done & bit(p)) || static_cast<unsigned>(__builtin_popcountll(reach[p] | bit(p))) != size)
        continue;
      const bool cycle = (reach[p] & bit(p)) != 0;
      bool u = cycle && (accepting & bit(p));
      int m = kTop;
      for (std::uint64_t c = comp[p]; c != 0; c &= c - 1)
        for (unsigned l = 0; l < nl; ++l) {
          const unsigned d = delta[low(c)][l];
          if (d != kNone && !(comp[p] & bit(d)) && useful[d]) {
            u = true;
            m = std::min(m, color[d]);
          }
        }
      if (!u)
        m = kTop;
      else if (cycle)
        m = (accepting & bit(p)) ? m - m % 2 : m - 1 + m % 2;
      for (std::uint64_t c = comp[p]; c != 0; c &= c - 1) {
        color[low(c)] = m;
        useful[low(c)] = u;
        acc[low(c)] = m % 2 == 0;
      }
      done |= comp[p];
    }
  if (!useful[0]) {
    Nba empty;
    empty.aps = a.aps;
    empty.add_state(false);
    if (!beats(bound, empty)) return std::optional<Nba>{};
    return std::optional<Nba>(std::move(empty));
  }
  // ---- Moore minimization: per letter, the class of the successor ----
  std::pmr::vector<std::uint8_t> cls(mem), ncls(n, 0, mem);
  std::size_t num = initial_classes(acc, useful, cls);
  auto& rep = w.rep;
  auto& hash = w.hash;
  auto same = [&](unsigned p, unsigned r) {
    if (acc[p] != acc[r]) return false;
    for (unsigned l = 0; l < nl; ++l) {
      const unsigned dp = delta[p][l], dr = delta[r][l];
      const int cp = dp != kNone && useful[dp] ? cls[dp] : -1;
      const int cr = dr != kNone && useful[dr] ? cls[dr] : -1;
      if (cp != cr) return false;
    }
    return true;
  };
  for (;;) {
    unsigned nnum = 0;
    for (unsigned p = 0; p < n; ++p) {
      if (!useful[p]) continue;
      std::uint64_t h = acc[p] ? 0x9E3779B97F4A7C15ull : 0;
      for (unsigned l = 0; l < nl; ++l) {
        const unsigned d = delta[p][l];
        h = (h ^ (d != kNone && useful[d] ? cls[d] : 0xFFu)) * 0x100000001B3ull;
      }
      hash[p] = h;
      unsigned c = 0;
      while (c < nnum && !(hash[rep[c]] == h && same(p, rep[c]))) ++c;
      if (c == nnum) {
        if (nnum == bound.states) return std::optional<Nba>{};  // refinement only splits
        rep[nnum++] = p;
      }
      ncls[p] = static_cast<std::uint8_t>(c);
    }
    const bool stable = nnum == num;
    cls.swap(ncls);
    num = nnum;
    if (stable) break;
  }
  // The quotient: class c from its first subset rep[c], one edge per
  // successor subset (in subset order) with the letters leading to it.
  auto row = [&](unsigned p, std::uint64_t* by) {
    std::fill(by, by + n, 0);
    for (unsigned l = 0; l < nl; ++l)
      if (delta[p][l] != kNone && useful[delta[p][l]]) by[delta[p][l]] |= bit(l);
  };
  auto& by = w.by;
  if (num == bound.states) {
    std::size_t edges = 0;
    for (unsigned c = 0; c < num; ++c) {
      row(rep[c], by);
      std::uint64_t classes = 0;
      for (unsigned d = 0; d < n; ++d)
        if (by[d] != 0) classes |= bit(cls[d]);
      edges += static_cast<std::size_t>(__builtin_popcountll(classes));
    }
    if (edges >= bound.edges) return std::optional<Nba>{};
  }
  Nba r;
  r.aps = a.aps;
  for (unsigned c = 0; c < num; ++c) r.add_state(acc[rep[c]]);
  r.initial = cls[0];
  for (unsigned c = 0; c < num; ++c) {
    row(rep[c], by);
    for (unsigned d = 0; d < n; ++d)
      if (by[d] != 0) r.add_edge(c, cls[d], space->to_bdd(LetterSet{by[d], 0, 0, 0}));
  }
  return std::optional<Nba>(std::move(r));
}

}  // namespace

std::optional<Nba> minimize_wdba(const Nba& a, std::size_t max_states, WdbaBound smaller_than) {
  ensure_bdd_init();
  if (auto r = minimize_wdba_small(a, max_states, smaller_than)) return std::move(*r);
  if (auto r = minimize_wdba_explicit(a, max_states, smaller_than)) return std::move(*r);
  // ---- subset construction ----
  std::map<std::vector<StateId>, StateId> id;
  std::vector<std::vector<StateId>> sets;
  Nba d;
  d.aps = a.aps;
  auto get = [&](std::vector<StateId> s) -> StateId {
    auto [it, fresh] = id.emplace(s, 0);
    if (fresh) {
      it->second = d.add_state(false);
      sets.push_back(std::move(s));
    }
    return it->second;
  };
  d.initial = get({a.initial});
  // Subsets expanded in order of discovery (breadth first).
  for (StateId p = 0; p < sets.size(); ++p) {
    if (sets.size() > max_states) return std::nullopt;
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
  Csr dadj(scratch.get()), states(scratch.get());
  for (StateId p = 0; p < n; ++p) {
    for (const NbaEdge& e : d.out[p]) dadj.dst.push_back(e.dst);
    dadj.end_row();
    states.dst.insert(states.dst.end(), sets[p].begin(), sets[p].end());
    states.end_row();
  }
  std::pmr::vector<char> acc(scratch.get()), useful(scratch.get());
  weak_colors(
      dadj, states, a,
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
  std::vector<std::size_t> cls;
  std::size_t num = initial_classes(acc, useful, cls);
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
  auto get = [&](StateId x, StateId y) {
    auto [it, fresh] = id.emplace(std::make_pair(x, y), 0);
    if (fresh) {
      it->second = p.add_state();
      of.emplace_back(x, y);
    }
    return it->second;
  };
  p.initial = get(a.initial, b.initial);
  for (StateId s = 0; s < of.size(); ++s) {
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
