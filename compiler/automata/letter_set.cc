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
  // Depth first from the roots; memo_ marks the visited nodes.
  std::pmr::vector<int>& stack = stack_;
  while (!stack.empty()) {
    const int r = stack.back();
    stack.pop_back();
    if (r <= 1 || !memo_.try_emplace(static_cast<std::uint32_t>(r), kVisited).second) continue;
    const int v = ::bdd_var(r);
    if (std::find(vars_.begin(), vars_.end(), v) == vars_.end()) {
      if (vars_.size() == kMaxVars) return false;
      vars_.push_back(v);
    }
    stack.push_back(::bdd_low(r));
    stack.push_back(::bdd_high(r));
  }
  const auto nv = static_cast<unsigned>(vars_.size());
  num_letters_ = 1u << nv;
  words_ = (num_letters_ + 63) / 64;
  for (unsigned w = 0; w < words_; ++w)
    all_[w] = num_letters_ >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << num_letters_) - 1;
  return true;
}

LetterSet LetterSpace::letters(const bdd& guard) {
  const int r = guard.id();
  if (r <= 1) return r == 0 ? LetterSet{} : all_;
  return letters_of(r);
}

LetterSet LetterSpace::letters_of(int r) {
  // Recursive: a path of a BDD over kMaxVars variables has at most that
  // many nodes.
  if (r <= 1) return r == 0 ? LetterSet{} : all_;
  const auto key = static_cast<std::uint32_t>(r);
  if (const std::uint32_t* at = memo_.find(key); at && *at != kVisited) return memo_letters_[*at];
  const auto i = static_cast<std::size_t>(std::find(vars_.begin(), vars_.end(), ::bdd_var(r)) -
                                          vars_.begin());
  const LetterSet l = letters_of(::bdd_low(r)), h = letters_of(::bdd_high(r));
  LetterSet m{};
  for (unsigned w = 0; w < words_; ++w) m[w] = (l[w] & ~kWithVar[i][w]) | (h[w] & kWithVar[i][w]);
  // (The recursion may have grown the index: insert now.)
  const auto index = static_cast<std::uint32_t>(memo_letters_.size());
  memo_letters_.push_back(m);
  auto [slot, fresh] = memo_.try_emplace(key, index);
  if (!fresh) *slot = index;
  return m;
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
