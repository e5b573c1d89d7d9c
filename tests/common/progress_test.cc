// The progress bar: its line, silence when disabled, clearing.
#include "compiler/common/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace vrpc {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

TEST(ProgressBar, RendersBarPercentAndDetail) {
  EXPECT_EQ(ProgressBar::render("planning", 0.5, "12 it", 10), "planning [#####-----]  50%  12 it");
  EXPECT_EQ(ProgressBar::render("x", 0, "", 4), "x [----]   0%");
  EXPECT_EQ(ProgressBar::render("x", 1.7, "", 4), "x [####] 100%");  // clamped
  EXPECT_EQ(ProgressBar::render("x", -1, "", 4), "x [----]   0%");
  EXPECT_EQ(ProgressBar::render("x", 0.999, "", 4), "x [###-]  99%");
}

TEST(ProgressBar, DisabledWritesNothing) {
  std::FILE* f = std::tmpfile();
  {
    ProgressBar bar("planning", false, f);
    EXPECT_FALSE(bar.enabled());
    bar.update(0.3, "a");
    bar.update(1.0, "b");
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

TEST(ProgressBar, EnabledDrawsInPlaceAndClears) {
  std::FILE* f = std::tmpfile();
  {
    ProgressBar bar("run", true, f, /*min_interval=*/3600);
    bar.update(0.25, "first");
    bar.update(0.5, "skipped: too soon");
    bar.update(1.0, "last");  // always drawn
    bar.finish();
    bar.update(0.9, "after finish");  // ignored
  }
  std::string s = contents(f);
  EXPECT_NE(s.find("\rrun ["), std::string::npos);
  EXPECT_NE(s.find("first"), std::string::npos);
  EXPECT_EQ(s.find("skipped"), std::string::npos);
  EXPECT_NE(s.find("100%  last"), std::string::npos);
  EXPECT_EQ(s.find("after finish"), std::string::npos);
  EXPECT_EQ(s.back(), '\r');  // the line is blanked and the cursor back at its start
  EXPECT_EQ(s.find('\n'), std::string::npos);
  std::fclose(f);
}

TEST(ProgressBar, NothingDrawnNothingCleared) {
  std::FILE* f = std::tmpfile();
  { ProgressBar bar("x", true, f); }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

}  // namespace
}  // namespace vrpc
