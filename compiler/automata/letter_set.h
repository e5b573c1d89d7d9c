// Explicit letter sets: for automata whose guards depend on few variables,
// a guard as the bit set of the valuations (letters) it contains, so that
// the reductions can test inclusion and intersection with word operations
// instead of building BDDs.
#pragma once

#include <bdd.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace vrpc::automata {

/// A set of letters over at most LetterSpace::kMaxVars variables: bit l is
/// letter l, whose bit i is the value of variable LetterSpace::vars[i].
using LetterSet = std::array<std::uint64_t, 4>;

/// The letters over the support of a family of guards (at most 8 variables).
class LetterSpace {
 public:
  static constexpr unsigned kMaxVars = 8;

  /// The space of the variables the guards depend on, or nullopt when they
  /// depend on more than kMaxVars.
  static std::optional<LetterSpace> of(const std::vector<bdd>& guards);
  /// The same from the root node numbers (bdd::id()) of live BDDs.
  static std::optional<LetterSpace> of_roots(const std::vector<int>& roots);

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
  bdd build(unsigned lo, unsigned count, const LetterSet& s) const;

  std::vector<int> vars_;
  unsigned num_letters_ = 1, words_ = 1;
  LetterSet all_{};
  /// The letters of a memoized BDD node, or null.
  const LetterSet* memoized(int node) const;

  // BDD node -> letters, as a sorted vector (guards have few nodes: no
  // allocation per node, unlike a hash map).
  std::vector<int> memo_nodes_;
  std::vector<LetterSet> memo_letters_;
  std::vector<int> stack_;  ///< letters()'s work stack, kept between calls
};

}  // namespace vrpc::automata
