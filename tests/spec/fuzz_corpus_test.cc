// The fuzz harness's properties (round trips, no crash) replayed on its seed
// corpus with the regular compiler, so the corpus stays a regression test
// without clang. The harness aborts on a violation.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "tests/fuzz/parse_fuzzer.cc"

namespace {

TEST(FuzzCorpus, EverySeedKeepsTheHarnessProperties) {
  namespace fs = std::filesystem;
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(std::string(VRPC_SOURCE_DIR) + "/tests/fuzz/corpus")) {
    std::ifstream in(e.path(), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0)
        << e.path();
    ++n;
  }
  EXPECT_GE(n, 20u);
}

}  // namespace
