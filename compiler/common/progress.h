// A progress bar for long commands (compile with a time limit, sim over
// many runs): drawn on stderr only when it is a terminal, silent otherwise,
// so logs and pipes stay clean.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

namespace vrpc {

/// One line `label [######------]  45%  detail`, redrawn in place (\r).
/// Updates closer than `min_interval` seconds apart are skipped (the last
/// one, at 100%, is always drawn). finish() (or the destructor) clears the
/// line. A disabled bar writes nothing at all.
class ProgressBar {
 public:
  /// A bar writing to `out` when `enabled`. The default enables it exactly
  /// when stderr is a terminal.
  explicit ProgressBar(std::string label, bool enabled = stderr_is_terminal(),
                       std::FILE* out = stderr, double min_interval = 0.1);
  /// Clears the line (finish()).
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Shows `fraction` (clamped to [0, 1]) and a short `detail`.
  void update(double fraction, std::string_view detail = "");
  /// Clears the line (once); later updates are ignored.
  void finish();
  /// Whether the bar draws anything.
  bool enabled() const { return enabled_; }

  /// Whether stderr is a terminal (isatty).
  static bool stderr_is_terminal();
  /// The text of one line, `bar_width` cells of bar (no \r, no padding).
  static std::string render(std::string_view label, double fraction, std::string_view detail,
                            int bar_width = 30);

 private:
  std::string label_;
  bool enabled_;
  std::FILE* out_;
  double min_interval_;
  bool drawn_ = false;
  bool finished_ = false;
  std::size_t last_length_ = 0;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace vrpc
