// Tests of FlatMap against std::unordered_map on random operations.
#include "compiler/common/flat_map.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <unordered_map>

namespace vrpc {
namespace {

TEST(FlatMap, AgreesWithUnorderedMap) {
  std::mt19937_64 rng(20261218);
  FlatMap<int> flat(4);
  std::unordered_map<std::uint64_t, int> ref;
  for (int op = 0; op < 200000; ++op) {
    // Keys from a small range (many repeats) or anywhere, including 0.
    const std::uint64_t key = op % 3 == 0 ? rng() : rng() % 5000;
    if (op % 50000 == 49999) {
      flat.clear();
      ref.clear();
      ASSERT_TRUE(flat.empty());
    }
    switch (rng() % 3) {
      case 0: {
        const int v = static_cast<int>(rng() % 1000);
        auto [p, inserted] = flat.try_emplace(key, v);
        auto [it, ref_inserted] = ref.try_emplace(key, v);
        ASSERT_EQ(inserted, ref_inserted);
        ASSERT_EQ(*p, it->second);
        break;
      }
      case 1: {
        const int* p = flat.find(key);
        auto it = ref.find(key);
        ASSERT_EQ(p != nullptr, it != ref.end());
        if (p) {
          ASSERT_EQ(*p, it->second);
        }
        break;
      }
      default:
        flat[key] += 1;
        ref[key] += 1;
    }
    ASSERT_EQ(flat.size(), ref.size());
  }
  for (const auto& [k, v] : ref) {
    const int* p = flat.find(k);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(*p, v);
  }
}

TEST(FlatMap, NonTrivialValuesAndShrinkingClear) {
  FlatMap<std::string> m;
  for (std::uint64_t k = 0; k < 10000; ++k) m[k * 7919] = std::to_string(k);
  EXPECT_EQ(m.size(), 10000u);
  EXPECT_EQ(*m.find(7919 * 1234), "1234");
  EXPECT_EQ(m.find(1), nullptr);
  m.clear(4);
  EXPECT_TRUE(m.empty());
  EXPECT_EQ(m.find(7919 * 1234), nullptr);
  m[5] = "five";
  EXPECT_EQ(*m.find(5), "five");
}

}  // namespace
}  // namespace vrpc
