// FlatMap: an open-addressing hash map from 64-bit integer keys, for the memo
// tables on the translator's hot paths (formula ids, pairs of ids, BDD node
// ids). std::unordered_map allocates a node per entry and reduces hashes
// modulo a prime; both cost more there than the lookups themselves.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace vrpc {

/// Linear probing over a power-of-two table of (key, value) slots kept at
/// most half full, with Fibonacci hashing of the key: a lookup usually
/// touches one cache line. The key kEmpty marks a free slot and cannot be
/// stored. No erase. Pointers to values stay valid only until the next
/// insertion.
template <class V>
class FlatMap {
 public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  /// An empty map with room for about `expected` entries before it grows.
  explicit FlatMap(std::size_t expected = 8) { allocate(capacity_for(expected)); }

  /// The value of `key`, or null.
  V* find(std::uint64_t key) {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (slots_[i].key == key) return &slots_[i].value;
      if (slots_[i].key == kEmpty) return nullptr;
    }
  }

  /// Inserts (key, v) unless `key` is present; returns its value and
  /// whether it was inserted.
  std::pair<V*, bool> try_emplace(std::uint64_t key, V v = V{}) {
    assert(key != kEmpty);
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = slot(key);
    for (; slots_[i].key != kEmpty; i = (i + 1) & mask_)
      if (slots_[i].key == key) return {&slots_[i].value, false};
    slots_[i].key = key;
    slots_[i].value = std::move(v);
    ++size_;
    return {&slots_[i].value, true};
  }

  /// The value of `key`, inserted default-constructed if absent.
  V& operator[](std::uint64_t key) { return *try_emplace(key).first; }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  /// Removes every entry; a table that grew large is shrunk back to the
  /// size for `expected` entries (clearing it would touch all of it).
  void clear(std::size_t expected = 8) {
    const std::size_t cap = capacity_for(expected);
    if (slots_.size() > 4 * cap) {
      allocate(cap);
      return;
    }
    for (Slot& s : slots_) s = Slot{};
    size_ = 0;
  }

 private:
  struct Slot {
    std::uint64_t key = kEmpty;
    V value{};
  };

  static std::size_t capacity_for(std::size_t expected) {
    std::size_t cap = 16;
    while (cap < 2 * expected) cap *= 2;
    return cap;
  }

  void allocate(std::size_t cap) {
    slots_.clear();
    slots_.resize(cap);  // default-constructed, not copied
    mask_ = cap - 1;
    shift_ = 64;
    for (std::size_t c = cap; c > 1; c >>= 1) --shift_;
    size_ = 0;
  }

  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    allocate(2 * old.size());
    for (Slot& s : old)
      if (s.key != kEmpty) try_emplace(s.key, std::move(s.value));
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

/// For maps keyed by a hash of a larger object (the object itself kept
/// elsewhere and compared on a hit): the key to try after `key` when its
/// slot holds another object. Never FlatMap's kEmpty.
inline std::uint64_t next_probe_key(std::uint64_t key) {
  do key = key * 0x9E3779B97F4A7C15ull + 1;
  while (key == ~std::uint64_t{0});
  return key;
}

}  // namespace vrpc
