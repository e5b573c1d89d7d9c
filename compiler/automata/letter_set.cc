#include "compiler/automata/letter_set.h"

#include <algorithm>

namespace vrpc::automata {

namespace {

/// Per variable i, the letters where it is true (bit i of the letter's
/// number), over the 256 letters of 8 variables; spaces of fewer letters
/// use a prefix of it.
constexpr std::array<LetterSet, LetterSpace::kMaxVars> make_with_var() {
  std::array<LetterSet, LetterSpace::kMaxVars> t{};
  for (unsigned i = 0; i < LetterSpace::kMaxVars; ++i)
    for (unsigned l = 0; l < 256; ++l)
      if (l >> i & 1) t[i][l / 64] |= std::uint64_t{1} << (l % 64);
  return t;
}
constexpr std::array<LetterSet, LetterSpace::kMaxVars> kWithVar = make_with_var();

}  // namespace

std::optional<LetterSpace> LetterSpace::of(const std::vector<bdd>& guards,
                                           std::pmr::memory_resource* mem) {
  LetterSpace sp(mem);
  sp.stack_.reserve(guards.size());
  for (const bdd& g : guards) sp.stack_.push_back(g.id());
  if (!sp.collect_vars()) return std::nullopt;
  return sp;
}

bool LetterSpace::collect_vars() {
  // The visited nodes, in memo_nodes_ (few nodes: a sorted vector beats a
  // hash set), cleared at the end.
  std::pmr::vector<int>& seen = memo_nodes_;
  std::pmr::vector<int>& stack = stack_;
  while (!stack.empty()) {
    const int r = stack.back();
    stack.pop_back();
    if (r <= 1) continue;
    auto pos = std::lower_bound(seen.begin(), seen.end(), r);
    if (pos != seen.end() && *pos == r) continue;
    seen.insert(pos, r);
    const int v = ::bdd_var(r);
    if (std::find(vars_.begin(), vars_.end(), v) == vars_.end()) {
      if (vars_.size() == kMaxVars) return false;
      vars_.push_back(v);
    }
    stack.push_back(::bdd_low(r));
    stack.push_back(::bdd_high(r));
  }
  seen.clear();
  const auto nv = static_cast<unsigned>(vars_.size());
  num_letters_ = 1u << nv;
  words_ = (num_letters_ + 63) / 64;
  for (unsigned w = 0; w < words_; ++w)
    all_[w] = num_letters_ >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << num_letters_) - 1;
  return true;
}

const LetterSet* LetterSpace::memoized(int node) const {
  auto it = std::lower_bound(memo_nodes_.begin(), memo_nodes_.end(), node);
  if (it == memo_nodes_.end() || *it != node) return nullptr;
  return &memo_letters_[static_cast<std::size_t>(it - memo_nodes_.begin())];
}

LetterSet LetterSpace::letters(const bdd& guard) {
  // Iterative post-order over the nodes not yet memoized.
  const int root = guard.id();
  auto known = [&](int r) { return r <= 1 || memoized(r) != nullptr; };
  auto value = [&](int r) { return r == 0 ? LetterSet{} : r == 1 ? all_ : *memoized(r); };
  std::pmr::vector<int>& stack = stack_;
  stack.assign(1, root);
  while (!stack.empty()) {
    const int r = stack.back();
    if (known(r)) {
      stack.pop_back();
      continue;
    }
    const int lo = ::bdd_low(r), hi = ::bdd_high(r);
    if (!known(lo) || !known(hi)) {
      if (!known(lo)) stack.push_back(lo);
      if (!known(hi)) stack.push_back(hi);
      continue;
    }
    const auto i = static_cast<std::size_t>(std::find(vars_.begin(), vars_.end(), ::bdd_var(r)) -
                                            vars_.begin());
    const LetterSet l = value(lo), h = value(hi);
    LetterSet m{};
    for (unsigned w = 0; w < words_; ++w)
      m[w] = (l[w] & ~kWithVar[i][w]) | (h[w] & kWithVar[i][w]);
    auto pos = std::lower_bound(memo_nodes_.begin(), memo_nodes_.end(), r);
    memo_letters_.insert(memo_letters_.begin() + (pos - memo_nodes_.begin()), m);
    memo_nodes_.insert(pos, r);
    stack.pop_back();
  }
  return value(root);
}

bdd LetterSpace::build(unsigned lo, unsigned count, const LetterSet& s) const {
  // The letters lo .. lo + count - 1 (an aligned power of two): all in s,
  // none in s, or split on the variable of the highest bit.
  bool any = false, every = true;
  if (count >= 64) {
    for (unsigned w = lo / 64; w < (lo + count) / 64; ++w) {
      any = any || s[w] != 0;
      every = every && s[w] == ~std::uint64_t{0};
    }
  } else {
    const std::uint64_t mask = ((std::uint64_t{1} << count) - 1) << (lo % 64);
    const std::uint64_t bits = s[lo / 64] & mask;
    any = bits != 0;
    every = bits == mask;
  }
  if (!any) return bddfalse;
  if (every) return bddtrue;
  const unsigned half = count / 2;
  unsigned i = 0;
  while ((1u << (i + 1)) < count) ++i;
  return bdd_ite(bdd_ithvar(vars_[i]), build(lo + half, half, s), build(lo, half, s));
}

bdd LetterSpace::to_bdd(const LetterSet& s) const {
  return build(0, num_letters_, s);
}

}  // namespace vrpc::automata
