#include "compiler/automata/ltl_to_tgba.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <deque>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "compiler/automata/bdd_dict.h"
#include "compiler/common/flat_map.h"
#include "compiler/ltl/print.h"
#include "compiler/ltl/simplify.h"

namespace vrpc::automata {

namespace {

using ltl::Formula;
using ltl::Op;

using Cube = IsopCube;

/// A cover as cubes end to end: cube i is lits[ends[i - 1], ends[i]) (no
/// allocation per cube; reused from state to state).
struct Cover {
  std::vector<std::pair<int, bool>> lits;
  std::vector<std::uint32_t> ends;
  void clear() {
    lits.clear();
    ends.clear();
  }
  void push_back(const Cube& c) {
    lits.insert(lits.end(), c.begin(), c.end());
    ends.push_back(static_cast<std::uint32_t>(lits.size()));
  }
  std::size_t size() const { return ends.size(); }
  std::span<const std::pair<int, bool>> operator[](std::size_t i) const {
    const std::uint32_t b = i == 0 ? 0 : ends[i - 1];
    return {lits.data() + b, lits.data() + ends[i]};
  }
};

/// Minato–Morreale irredundant sum of products of the interval [lo, hi]
/// (lo <= f <= hi). The recursion is memoized on (lo, hi), since sub-BDDs
/// are shared; cubes are then emitted by walking the memoized recursion
/// tree with a prefix stack (no cover is copied).
class Isop {
 public:
  Isop() : index_(64) {}  // grows with use: a large table costs its first translation page faults

  /// Appends to `cover` cubes whose disjunction lies in [lo, hi]. `hi` must
  /// be positive unate in the variables from `positive_from` on (as the
  /// expansions are in the next and promise variables), which saves
  /// operations whose results are then known.
  void run(const bdd& lo, const bdd& hi, int positive_from, Cover& cover) {
    positive_from_ = positive_from;
    // The cover depends only on the BDDs (cubes are over variable indices),
    // so the memo is shared by all translations; it is dropped when large.
    if (entries_.size() > kMaxMemo) clear();
    compute(lo.id(), hi.id());
    Cube prefix;
    emit(lo.id(), hi.id(), prefix, cover);
  }

  ~Isop() { clear(); }

 private:
  // On BuDDy node numbers: every node an entry stores holds one reference
  // (taken once, dropped with the memo), so the recursion pays no reference
  // updates for temporaries but the two unions it builds. Children of a
  // referenced node need none (the garbage collector marks from roots).
  struct Entry {
    int lo, hi;  // the key
    int result;
    int var = 0;
    int lo0, hi0, lo1, hi1, los, his;  // the three sub-intervals
  };

  static int ref(int f) { return ::bdd_addref(f); }

  void clear() {
    for (const Entry& e : entries_)
      for (int f : {e.lo, e.hi, e.result, e.lo0, e.hi0, e.lo1, e.hi1, e.los, e.his})
        ::bdd_delref(f);
    entries_.clear();
    index_.clear(64);
  }

  static std::uint64_t key(int lo, int hi) {
    return (std::uint64_t{static_cast<std::uint32_t>(lo)} << 32) | static_cast<std::uint32_t>(hi);
  }

  /// The cover's BDD (held by its entry, or a constant).
  int compute(int lo, int hi) {
    if (lo == 0) return 0;
    if (hi == 1) return 1;
    // The entry is filled in place (a deque does not move its elements when
    // the recursion appends); sub-intervals are strictly lower in the BDDs,
    // so the recursion never meets this unfinished entry.
    const auto at = static_cast<std::uint32_t>(entries_.size());
    auto [slot, inserted] = index_.try_emplace(key(lo, hi), at);
    if (!inserted) return entries_[*slot].result;
    Entry& e = entries_.emplace_back();
    e.lo = ref(lo);
    e.hi = ref(hi);
    const int vl = lo == 1 ? INT32_MAX : bdd_var2level(::bdd_var(lo));
    const int vh = hi == 0 ? INT32_MAX : bdd_var2level(::bdd_var(hi));
    const int level = std::min(vl, vh);
    e.var = bdd_level2var(level);
    const int l0 = vl == level ? ::bdd_low(lo) : lo, l1 = vl == level ? ::bdd_high(lo) : lo;
    const int h0 = vh == level ? ::bdd_low(hi) : hi, h1 = vh == level ? ::bdd_high(hi) : hi;
    // a - b is a & !b in one operation. Where hi is positive unate in the
    // variable, h0 <= h1, so l0 - h1 is false (l0 <= h0) and h0 & h1 is h0.
    const bool unate = e.var >= positive_from_;
    e.lo0 = ref(unate ? 0 : ::bdd_apply(l0, h1, bddop_diff));
    e.hi0 = ref(h0);
    const int r0 = compute(e.lo0, e.hi0);
    e.lo1 = ref(::bdd_apply(l1, h0, bddop_diff));
    e.hi1 = ref(h1);
    const int r1 = compute(e.lo1, e.hi1);
    const int d1 = ref(::bdd_apply(l1, r1, bddop_diff));
    const int d0 = unate ? l0 : ref(::bdd_apply(l0, r0, bddop_diff));
    e.los = ref(::bdd_apply(d0, d1, bddop_or));
    ::bdd_delref(d1);
    if (!unate) ::bdd_delref(d0);
    e.his = ref(unate ? h0 : ::bdd_apply(h0, h1, bddop_and));
    const int rs = compute(e.los, e.his);
    const int split = ref(::bdd_ite(bdd_ithvar(e.var).id(), r1, r0));
    e.result = ref(::bdd_apply(split, rs, bddop_or));
    ::bdd_delref(split);
    return e.result;
  }

  void emit(int lo, int hi, Cube& prefix, Cover& cover) {
    if (lo == 0) return;
    if (hi == 1) {
      cover.push_back(prefix);
      return;
    }
    const Entry& e = entries_[*index_.find(key(lo, hi))];
    prefix.emplace_back(e.var, false);
    emit(e.lo0, e.hi0, prefix, cover);
    prefix.back().second = true;
    emit(e.lo1, e.hi1, prefix, cover);
    prefix.pop_back();
    emit(e.los, e.his, prefix, cover);
  }

  // Small: the memo's entries keep their BDD nodes alive, and a large memo
  // (it was 1 << 16) spreads the node table and the memo itself over more
  // memory than the caches hold, which slowed every new BDD operation (the
  // first translation of robotics formulas by ~15 %); sharing within a
  // translation and its inner translations needs far fewer entries.
  static constexpr std::size_t kMaxMemo = 1 << 12;
  int positive_from_ = INT32_MAX;
  FlatMap<std::uint32_t> index_;  // (lo, hi) node ids -> entry
  std::deque<Entry> entries_;
};

/// The same Minato–Morreale recursion as Isop, on truth tables, for
/// functions of at most kMaxVars variables (most expansions: the cubes are
/// then found without a BDD operation). The variable split at each step is
/// the first in BDD order that either bound depends on, as in Isop, and the
/// sub-intervals are the same, so the cover is the same, cube for cube and
/// in the same order. The first variable in BDD order is the table's most
/// significant bit, so that the cofactors on it are the table's two halves:
/// the tables halve at each level of the recursion.
class TruthIsop {
 public:
  static constexpr int kMaxVars = 14;

  /// Appends the irredundant cover of `f` to `cover` and returns true, or
  /// returns false (nothing appended) when `f` depends on more than
  /// kMaxVars variables. `positive_from` as for Isop::run.
  bool run(const bdd& f, int positive_from, Cover& cover) {
    vars_.clear();
    // (BuDDy gives false as the support of a constant.) Walked on node
    // numbers: `support` holds the cube.
    const bdd support = bdd_support(f);
    for (int s = support.id(); s > 1; s = ::bdd_high(s)) {
      if (vars_.size() == kMaxVars) return false;
      vars_.push_back(::bdd_var(s));  // the support cube lists them by level
    }
    k_ = static_cast<int>(vars_.size());
    positive_from_ = positive_from;
    const std::size_t w = words(k_);
    // The recursion's tables: a few per level, each half the one above
    // (every word is written before it is read: no clearing).
    if (arena_.size() < 8 * (2 * w + 8)) arena_.resize(8 * (2 * w + 8));
    top_ = 0;
    Word* t = alloc(k_);
    fill(f.id(), k_, t);
    prefix_.clear();
    compute(t, t, k_, prefix_, cover, alloc(k_));
    return true;
  }

 private:
  using Word = std::uint64_t;

  // Bit position i < 6 within a word: the bits where it is 1.
  static constexpr Word kMask[6] = {0xAAAAAAAAAAAAAAAAull, 0xCCCCCCCCCCCCCCCCull,
                                    0xF0F0F0F0F0F0F0F0ull, 0xFF00FF00FF00FF00ull,
                                    0xFFFF0000FFFF0000ull, 0xFFFFFFFF00000000ull};

  // A table over the n lowest bit positions; below 6 positions it fills a
  // word, its 2^n bits repeated, so that constants and cofactors need no
  // special case.
  static std::size_t words(int n) { return n <= 6 ? 1 : std::size_t{1} << (n - 6); }
  Word* alloc(int n) {
    Word* p = arena_.data() + top_;
    top_ += words(n);
    return p;
  }
  // The variable at bit position p (the first in BDD order is at k - 1).
  int var_at(int p) const { return vars_[k_ - 1 - p]; }

  // Writes the table of BDD node `f` over the n lowest positions (f depends
  // on no variable above them) into t. On node numbers, without reference
  // counting: the caller holds the root, and no BDD is built meanwhile.
  void fill(int f, int n, Word* t) {
    const std::size_t w = words(n);
    if (f <= 1) {
      std::fill(t, t + w, f == 1 ? ~Word{0} : Word{0});
      return;
    }
    if (n <= 6) {
      t[0] = word_of(f);
      return;
    }
    const std::size_t half = w / 2;
    if (position(f) < n - 1) {  // f does not depend on position n - 1
      fill(f, n - 1, t);
      std::copy(t, t + half, t + half);
      return;
    }
    fill(::bdd_low(f), n - 1, t);
    fill(::bdd_high(f), n - 1, t + half);
  }

  Word word_of(int f) {
    if (f <= 1) return f == 1 ? ~Word{0} : Word{0};
    const int p = position(f);
    return (kMask[p] & word_of(::bdd_high(f))) | (~kMask[p] & word_of(::bdd_low(f)));
  }

  // The bit position of the variable of node f.
  int position(int f) const {
    const int v = ::bdd_var(f);
    return k_ - 1 - static_cast<int>(std::find(vars_.begin(), vars_.end(), v) - vars_.begin());
  }

  static bool all(const Word* t, std::size_t w, Word v) {
    for (std::size_t i = 0; i < w; ++i)
      if (t[i] != v) return false;
    return true;
  }

  // The recursion on tables of n positions (one word up to 6: compute1);
  // writes the cover's table into r (words(n) words).
  void compute(const Word* lo, const Word* hi, int n, Cube& prefix, Cover& cover,
               Word* r) {
    if (n <= 6) {
      r[0] = compute1(lo[0], hi[0], n, prefix, cover);
      return;
    }
    const std::size_t w = words(n);
    if (all(lo, w, 0)) {
      std::fill(r, r + w, Word{0});
      return;
    }
    if (all(hi, w, ~Word{0})) {
      std::fill(r, r + w, ~Word{0});
      cover.push_back(prefix);
      return;
    }
    const std::size_t half = w / 2;
    const Word *l0 = lo, *l1 = lo + half, *h0 = hi, *h1 = hi + half;
    if (std::equal(l0, l0 + half, l1) && std::equal(h0, h0 + half, h1)) {
      // Neither bound depends on the top position: the next one.
      compute(l0, h0, n - 1, prefix, cover, r);
      std::copy(r, r + half, r + half);
      return;
    }
    const int var = var_at(n - 1);
    const bool unate = var >= positive_from_;
    const std::size_t mark = top_;
    Word *sub_lo = alloc(n - 1), *sub_hi = alloc(n - 1), *r0 = alloc(n - 1), *r1 = alloc(n - 1),
         *rs = alloc(n - 1);
    auto recurse = [&](const Word* a, const Word* b, Word* out) {
      compute(a, b, n - 1, prefix, cover, out);
    };
    prefix.emplace_back(var, false);
    for (std::size_t i = 0; i < half; ++i) sub_lo[i] = unate ? 0 : l0[i] & ~h1[i];
    recurse(sub_lo, h0, r0);
    prefix.back().second = true;
    for (std::size_t i = 0; i < half; ++i) sub_lo[i] = l1[i] & ~h0[i];
    recurse(sub_lo, h1, r1);
    prefix.pop_back();
    for (std::size_t i = 0; i < half; ++i) {
      sub_lo[i] = (unate ? l0[i] : l0[i] & ~r0[i]) | (l1[i] & ~r1[i]);
      sub_hi[i] = unate ? h0[i] : h0[i] & h1[i];
    }
    recurse(sub_lo, sub_hi, rs);
    for (std::size_t i = 0; i < half; ++i) {
      r[i] = r0[i] | rs[i];
      r[half + i] = r1[i] | rs[i];
    }
    top_ = mark;
  }

  // The recursion on one word: positions below n.
  Word compute1(Word lo, Word hi, int n, Cube& prefix, Cover& cover) {
    if (lo == 0) return 0;
    if (hi == ~Word{0}) {
      cover.push_back(prefix);
      return ~Word{0};
    }
    auto depends = [](Word t, int p) {
      return ((t & kMask[p]) >> (1 << p)) != (t & ~kMask[p]);
    };
    int p = n - 1;
    while (!depends(lo, p) && !depends(hi, p)) --p;
    const int sh = 1 << p;
    const Word m = kMask[p];
    auto c0 = [&](Word t) { return (t & ~m) | ((t & ~m) << sh); };
    auto c1 = [&](Word t) { return (t & m) | ((t & m) >> sh); };
    const Word l0 = c0(lo), l1 = c1(lo), h0 = c0(hi), h1 = c1(hi);
    const int var = var_at(p);
    const bool unate = var >= positive_from_;
    prefix.emplace_back(var, false);
    const Word r0 = compute1(unate ? 0 : l0 & ~h1, h0, p, prefix, cover);
    prefix.back().second = true;
    const Word r1 = compute1(l1 & ~h0, h1, p, prefix, cover);
    prefix.pop_back();
    const Word rs =
        compute1((unate ? l0 : l0 & ~r0) | (l1 & ~r1), unate ? h0 : h0 & h1, p, prefix, cover);
    return (m & r1) | (~m & r0) | rs;
  }

  int k_ = 0, positive_from_ = INT32_MAX;
  Cube prefix_;            // the literals above the current recursion
  std::vector<int> vars_;  // the support, in BDD order
  std::vector<Word> arena_;
  std::size_t top_ = 0;
};

/// The Isop memo shared by every translation.
Isop& shared_isop() {
  static Isop* isop = new Isop();
  return *isop;
}

class Translator {
 public:
  Translator(Formula f, bool simplify_states, std::vector<Formula>* state_formulas)
      : simplify_states_(simplify_states), deferred_(state_formulas) {
    aps_ = ltl::atomic_propositions(f);
    for (Formula ap : aps_) bdd_var(ap);
    base_ = bdd_num_ap_vars();
    root_ = f;
  }

  Tgba run() {
    Tgba t;
    t.aps = aps_;
    std::deque<StateId> todo;
    t.initial = state_of(t, root_, todo);
    struct Raw {
      StateId src, dst;
      bdd guard;
      Marks promised;
    };
    std::vector<Raw> raws;
    while (!todo.empty()) {
      StateId s = todo.front();
      todo.pop_front();
      Formula sf = state_formula_[s];
      bdd expansion = tr(sf);
      Cover& cubes = cubes_;
      cubes.clear();
      if (!truth_isop_.run(expansion, base_, cubes))
        shared_isop().run(expansion, expansion, base_, cubes);
      for (std::size_t ci = 0; ci < cubes.size(); ++ci) {
        const std::span<const std::pair<int, bool>> c = cubes[ci];
        bdd guard = bddtrue;
        std::vector<Formula>& next = cube_next_;  // reused from cube to cube
        next.clear();
        Marks promised = 0;
        for (auto [v, pos] : c) {
          if (v < base_) {
            guard &= pos ? bdd_ithvar(v) : bdd_nithvar(v);
            continue;
          }
          assert(pos);
          const Scratch& sc = scratch_[v - base_];
          if (sc.is_promise)
            promised |= Marks{1} << sc.promise_index;
          else
            next.push_back(sc.f);
        }
        Formula dst = Formula::And(std::span<const Formula>(next));
        if (dst.is_ff()) continue;
        StateId d = state_of(t, dst, todo);
        raws.push_back({s, d, guard, promised});
      }
    }
    t.num_sets = static_cast<unsigned>(promises_.size());
    const Marks all = t.all_sets();
    for (const Raw& r : raws) t.add_edge(r.src, r.dst, r.guard, all & ~r.promised);
    // Remove letters of edges dominated by an edge to the same state with
    // more marks.
    for (auto& edges : t.out) {
      for (TgbaEdge& e : edges)
        for (const TgbaEdge& o : edges)
          if (&o != &e && o.dst == e.dst && (o.acc & e.acc) == e.acc && o.acc != e.acc)
            e.guard -= o.guard;
      std::erase_if(edges, [](const TgbaEdge& e) { return e.guard == bddfalse; });
    }
    return t;
  }

 private:
  struct Scratch {
    bool is_promise;
    Formula f;
    unsigned promise_index;
  };

  StateId state_of(Tgba& t, Formula f, std::deque<StateId>& todo) {
    if (const StateId* s = state_id_.find(f.id())) return *s;
    // Symbolic merge: formulas with the same expansion have the same edges
    // and marks, hence the same language.
    int key = simplify_states_ ? tr(f).id() : -1 - static_cast<int>(state_formula_.size());
    if (const StateId* merged = state_of_tr_.find(static_cast<std::uint32_t>(key))) {
      const StateId m = *merged;
      state_id_.try_emplace(f.id(), m);
      return m;
    }
    StateId s = t.add_state();
    if (deferred_) {
      t.names.push_back(kDeferredName + std::to_string(deferred_->size()));
      deferred_->push_back(f);
    } else {
      t.names.push_back(ltl::to_string(f));
    }
    state_id_.try_emplace(f.id(), s);
    state_of_tr_.try_emplace(static_cast<std::uint32_t>(key), s);
    state_formula_.push_back(f);
    todo.push_back(s);
    return s;
  }

  int new_scratch(Scratch sc) {
    int v = base_ + static_cast<int>(scratch_.size());
    if (v >= bdd_varnum()) bdd_extvarnum(std::max(16, bdd_varnum() / 2));
    scratch_.push_back(sc);
    return v;
  }

  bdd next_var(Formula f) {
    if (const int* v = next_.find(f.id())) return bdd_ithvar(*v);
    int v = new_scratch({false, f, 0});
    next_.try_emplace(f.id(), v);
    return bdd_ithvar(v);
  }

  bdd promise_var(Formula f) {
    if (const int* v = promise_.find(f.id())) return bdd_ithvar(*v);
    if (promises_.size() >= 64)
      throw std::length_error("LTL translation: more than 64 eventualities in " +
                              ltl::to_string(root_));
    int v = new_scratch({true, f, static_cast<unsigned>(promises_.size())});
    promises_.push_back(f);
    promise_.try_emplace(f.id(), v);
    return bdd_ithvar(v);
  }

  bdd tr(Formula f) {
    if (const bdd* r = tr_.find(f.id())) return *r;
    bdd r;
    switch (f.kind()) {
      case Op::kTrue:
        r = bddtrue;
        break;
      case Op::kFalse:
        r = bddfalse;
        break;
      case Op::kAp:
        r = bdd_of_ap(f);
        break;
      case Op::kNot:
        if (f[0].kind() != Op::kAp)
          throw std::invalid_argument("ltl_to_tgba: formula not in NNF: " + ltl::to_string(f));
        r = !bdd_of_ap(f[0]);
        break;
      case Op::kX:
        r = next_var(f[0]);
        break;
      case Op::kF:
        r = tr(f[0]) | (next_var(f) & promise_var(f[0]));
        break;
      case Op::kG:
        // G F a: the next state G F a implies F a, so postponing a needs
        // only the promise (no state for F a beside it), as in Spot's
        // translation.
        if (f[0].kind() == Op::kF)
          r = (tr(f[0][0]) | promise_var(f[0][0])) & next_var(f);
        else
          r = tr(f[0]) & next_var(f);
        break;
      case Op::kAnd:
        r = bddtrue;
        for (std::size_t i = 0; i < f.size(); ++i) r &= tr(f[i]);
        break;
      case Op::kOr:
        r = bddfalse;
        for (std::size_t i = 0; i < f.size(); ++i) r |= tr(f[i]);
        break;
      case Op::kU:
        r = tr(f[1]) | (tr(f[0]) & next_var(f) & promise_var(f[1]));
        break;
      case Op::kW:
        r = tr(f[1]) | (tr(f[0]) & next_var(f));
        break;
      case Op::kR:
        r = tr(f[1]) & (tr(f[0]) | next_var(f));
        break;
      case Op::kM:
        r = tr(f[1]) & (tr(f[0]) | (next_var(f) & promise_var(f[0])));
        break;
      default:
        throw std::invalid_argument("ltl_to_tgba: formula not in NNF: " + ltl::to_string(f));
    }
    tr_.try_emplace(f.id(), r);
    return r;
  }

  bool simplify_states_;
  TruthIsop truth_isop_;
  Cover cubes_;  // the cubes of the state being expanded
  std::vector<Formula> cube_next_;  // the next-state obligations of one cube
  std::vector<Formula>* deferred_;
  Formula root_;
  std::vector<Formula> aps_;
  int base_ = 0;
  std::vector<Scratch> scratch_;
  // Keyed by formula ids (state_of_tr_ by the expansion's BDD id; the
  // keys of unmerged states are negative, kept as 32-bit patterns).
  FlatMap<int> next_, promise_;
  std::vector<Formula> promises_;
  FlatMap<bdd> tr_{16};
  FlatMap<StateId> state_id_{16};
  FlatMap<StateId> state_of_tr_{16};  // expansion BDD id -> state
  std::vector<Formula> state_formula_;
};

}  // namespace

Tgba ltl_to_tgba(Formula f, bool simplify_states) {
  ensure_bdd_init();
  return Translator(f, simplify_states, nullptr).run();
}

Tgba ltl_to_tgba(Formula f, bool simplify_states, std::vector<Formula>& state_formulas) {
  ensure_bdd_init();
  return Translator(f, simplify_states, &state_formulas).run();
}

std::vector<IsopCube> irredundant_cover(const bdd& f, int positive_from, bool truth_tables) {
  ensure_bdd_init();
  Cover cover;
  TruthIsop tt;
  if (!truth_tables || !tt.run(f, positive_from, cover))
    shared_isop().run(f, f, positive_from, cover);
  std::vector<IsopCube> out;
  for (std::size_t i = 0; i < cover.size(); ++i) out.emplace_back(cover[i].begin(), cover[i].end());
  return out;
}

void resolve_deferred_names(std::vector<std::string>& names,
                            const std::vector<Formula>& state_formulas) {
  for (std::string& name : names) {
    if (name.empty() || name[0] != kDeferredName[0]) continue;
    std::size_t end = 1, idx = 0;
    for (; end < name.size() && name[end] >= '0' && name[end] <= '9'; ++end)
      idx = 10 * idx + static_cast<std::size_t>(name[end] - '0');
    std::string resolved = ltl::to_string(state_formulas.at(idx));
    resolved.append(name, end);
    name = std::move(resolved);
  }
}

}  // namespace vrpc::automata
