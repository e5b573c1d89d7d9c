// The HOA fuzz harness's properties replayed on its seed corpus with the
// regular compiler (the harness aborts on a violation).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "tests/fuzz/hoa_fuzzer.cc"

namespace {

TEST(HoaFuzzCorpus, EverySeedKeepsTheHarnessProperties) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(VRPC_SOURCE_DIR) +
                                                           "/tests/fuzz/hoa_corpus")) {
    std::ifstream in(e.path(), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0)
        << e.path();
    ++n;
  }
  EXPECT_GE(n, 9u);
}

}  // namespace
