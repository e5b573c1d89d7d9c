#include "compiler/common/diagnostic.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "compiler/common/atomic_write.h"

namespace vrpc {
namespace {

TEST(SourceFile, LineColCountsCodePoints) {
  auto f = std::make_shared<const SourceFile>("t.mission", "ab\n□◇x y\nlast");
  EXPECT_EQ(f->line_count(), 3u);
  LineCol lc = f->line_col(3 + 6);  // after "□◇" (3 bytes each)
  EXPECT_EQ(lc.line, 2u);
  EXPECT_EQ(lc.col, 3u);
  EXPECT_EQ(f->line_text(2), "□◇x y");
  EXPECT_EQ(f->line_text(3), "last");
  EXPECT_EQ(f->line_text(4), "");
}

TEST(Diagnostic, RendersLocationSourceLineAndCaretRun) {
  auto f = std::make_shared<const SourceFile>("specs/a.mission", "task G F dotor\n");
  Diagnostics ds;
  ds.error(f, Span{9, 14}, "unknown name 'dotor'");
  EXPECT_EQ(render_to_string(ds),
            "vrpc: specs/a.mission:1:10: error: unknown name 'dotor'\n"
            "  task G F dotor\n"
            "           ^~~~~\n");
}

TEST(Diagnostic, CaretUnderUnicodeAndTabs) {
  auto f = std::make_shared<const SourceFile>("x", "\t□◇ (a\n");
  Diagnostics ds;
  ds.error(f, Span{8, 9}, "expected ')'");
  EXPECT_EQ(render_to_string(ds), "vrpc: x:1:5: error: expected ')'\n  \t□◇ (a\n  \t   ^\n");
}

TEST(Diagnostic, WarningsHaveNamesAndCanBeDisabled) {
  auto f = std::make_shared<const SourceFile>("x", "task a");
  Diagnostics ds;
  ds.warning(f, Span{5, 6}, "implied-conjunct", "conjunct 1 repeats conjunct 1");
  std::string on = render_to_string(ds);
  EXPECT_NE(on.find("warning: conjunct 1 repeats conjunct 1 [-Wimplied-conjunct]"),
            std::string::npos);
  RenderOptions off;
  off.disabled = {"implied-conjunct"};
  EXPECT_EQ(render_to_string(ds, off), "");
  EXPECT_FALSE(ds.has_errors());
}

TEST(Diagnostic, NoFileMeansNoLocation) {
  Diagnostics ds;
  ds.error(nullptr, {}, "bad value 'x' for --format; choices are text, dot, hoa");
  EXPECT_EQ(render_to_string(ds),
            "vrpc: error: bad value 'x' for --format; choices are text, dot, hoa\n");
}

TEST(Diagnostic, ClosestMatch) {
  EXPECT_EQ(closest_match("tsak", {"task", "let", "map", "mission"}), "task");
  EXPECT_EQ(closest_match("mision", {"task", "let", "map", "mission"}), "mission");
  EXPECT_EQ(closest_match("zzzzzz", {"task", "let"}), "");
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(AtomicWrite, ReplacesWholeFileAndLeavesNoTemporary) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "vrpc_atomic_write_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string path = (dir / "out.txt").string();
  write_file_atomically(path, "first");
  write_file_atomically(path, "second");
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_THROW(write_file_atomically((dir / "missing" / "x").string(), "y"), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vrpc

#include "compiler/common/sha256.h"

namespace vrpc {
namespace {

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

}  // namespace
}  // namespace vrpc
