// Tests of Scratch: containers in it keep their contents, alignment holds,
// nested scratches and allocations beyond the thread-local buffer work, and
// the buffer is reused after the outermost scratch dies.
#include "compiler/common/scratch.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory_resource>
#include <numeric>
#include <random>
#include <vector>

namespace vrpc {
namespace {

TEST(Scratch, VectorsOfVectorsKeepTheirContents) {
  Scratch scratch;
  std::pmr::vector<std::pmr::vector<int>> rows(50, scratch.get());
  std::mt19937 rng(20261218);
  std::vector<std::vector<int>> ref(50);
  for (int op = 0; op < 20000; ++op) {
    const auto r = rng() % 50;
    const int v = static_cast<int>(rng());
    rows[r].push_back(v);
    ref[r].push_back(v);
  }
  for (std::size_t r = 0; r < 50; ++r) {
    ASSERT_EQ(rows[r].size(), ref[r].size());
    EXPECT_TRUE(std::equal(rows[r].begin(), rows[r].end(), ref[r].begin()));
    // The inner vectors took the scratch's resource.
    EXPECT_EQ(rows[r].get_allocator().resource(), scratch.get());
  }
}

TEST(Scratch, AllocationsAreAligned) {
  Scratch scratch;
  std::pmr::memory_resource* mem = scratch.get();
  for (std::size_t size : {1, 3, 8, 24, 100, 4096}) {
    for (std::size_t align : {1, 2, 8, 16, 32, 64}) {
      void* p = mem->allocate(size, align);
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % align, 0u) << size << " " << align;
      mem->deallocate(p, size, align);
    }
  }
}

TEST(Scratch, NestsAndGrowsBeyondItsBuffer) {
  Scratch outer;
  std::pmr::vector<std::uint64_t> a(outer.get());
  {
    Scratch inner;  // heap blocks only: the buffer belongs to `outer`
    std::pmr::vector<std::uint64_t> b(inner.get());
    for (std::uint64_t i = 0; i < 100000; ++i) b.push_back(i);
    EXPECT_EQ(std::accumulate(b.begin(), b.end(), std::uint64_t{0}), 99999ull * 100000 / 2);
  }
  // Well past the thread-local buffer (8 bytes x 100,000 > 64 KB).
  for (std::uint64_t i = 0; i < 100000; ++i) a.push_back(3 * i);
  EXPECT_EQ(a[77777], 3u * 77777);
}

TEST(Scratch, BufferIsReusedAfterTheOutermostDies) {
  const void* first = nullptr;
  {
    Scratch s;
    first = s.get()->allocate(16, 16);
  }
  Scratch again;
  EXPECT_EQ(again.get()->allocate(16, 16), first);
}

}  // namespace
}  // namespace vrpc
