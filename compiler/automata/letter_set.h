// Explicit letter sets: for automata whose guards depend on few variables,
// a guard as the bit set of the valuations (letters) it contains, so that
// the reductions can test inclusion and intersection with word operations
// instead of building BDDs.
#pragma once

#include <bdd.h>

#include <array>
#include <cstdint>
#include <memory_resource>
#include <optional>
#include <vector>

#include "compiler/common/flat_map.h"

namespace vrpc::automata {

/// A set of letters over at most LetterSpace::kMaxVars variables: bit l is
/// letter l, whose bit i is the value of variable LetterSpace::vars[i].
using LetterSet = std::array<std::uint64_t, 4>;

/// The letters over the support of a family of guards (at most 8 variables).
class LetterSpace {
 public:
  static constexpr unsigned kMaxVars = 8;

  /// The space of the variables the guards depend on, or nullopt when they
  /// depend on more than kMaxVars. The space's vectors live in `mem` (which
  /// must outlive it).
  static std::optional<LetterSpace> of(
      const std::vector<bdd>& guards,
      std::pmr::memory_resource* mem = std::pmr::get_default_resource());
  /// The same from the root node numbers (bdd::id()) of live BDDs.
  template <class Roots>
  static std::optional<LetterSpace> of_roots(
      const Roots& roots, std::pmr::memory_resource* mem = std::pmr::get_default_resource()) {
    LetterSpace sp(mem);
    for (int r : roots) sp.stack_.push_back(r);
    if (!sp.collect_vars()) return std::nullopt;
    return sp;
  }

  /// The letters of `guard` (a BDD over the space's variables).
  LetterSet letters(const bdd& guard);
  /// The BDD of a set of letters.
  bdd to_bdd(const LetterSet& s) const;

  /// The number of letters (2 to the number of variables).
  unsigned num_letters() const { return num_letters_; }
  /// The number of 64-bit words in use.
  unsigned words() const { return words_; }
  /// Whether the two sets share a letter.
  bool intersects(const LetterSet& a, const LetterSet& b) const {
    for (unsigned w = 0; w < words_; ++w)
      if (a[w] & b[w]) return true;
    return false;
  }
  /// Whether `a` is included in `b`.
  bool subset(const LetterSet& a, const LetterSet& b) const {
    for (unsigned w = 0; w < words_; ++w)
      if (a[w] & ~b[w]) return false;
    return true;
  }
  /// Whether the set is empty.
  bool empty(const LetterSet& a) const {
    for (unsigned w = 0; w < words_; ++w)
      if (a[w]) return false;
    return true;
  }

 private:
  explicit LetterSpace(std::pmr::memory_resource* mem)
      : vars_(mem), memo_letters_(mem), stack_(mem) {}
  /// Collects the variables of the nodes reachable from stack_ (emptied);
  /// false when there are more than kMaxVars.
  bool collect_vars();
  bdd build(unsigned lo, unsigned count, const LetterSet& s) const;

  std::pmr::vector<int> vars_;
  unsigned num_letters_ = 1, words_ = 1;
  LetterSet all_{};
  /// letters() of a node other than a constant.
  LetterSet letters_of(int node);

  // The letters of the BDD nodes met so far (an open-addressing index: no
  // allocation per node, one probe per lookup).
  static constexpr std::uint32_t kVisited = UINT32_MAX - 1;  ///< in memo_, letters not known yet
  FlatMap<std::uint32_t> memo_{32};  ///< BDD node -> index in memo_letters_ (or kVisited)
  std::pmr::vector<LetterSet> memo_letters_;
  std::pmr::vector<int> stack_;  ///< work stack, kept between calls
};

}  // namespace vrpc::automata
