#include "compiler/common/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace vrpc {

ProgressBar::ProgressBar(std::string label, bool enabled, std::FILE* out, double min_interval)
    : label_(std::move(label)), enabled_(enabled && out), out_(out), min_interval_(min_interval) {}

ProgressBar::~ProgressBar() {
  finish();
}

bool ProgressBar::stderr_is_terminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

std::string ProgressBar::render(std::string_view label, double fraction, std::string_view detail,
                                int bar_width) {
  if (!std::isfinite(fraction)) fraction = 0;
  fraction = std::clamp(fraction, 0.0, 1.0);
  int filled = static_cast<int>(std::floor(fraction * bar_width + 1e-9));
  std::string s(label);
  s += " [" + std::string(filled, '#') + std::string(bar_width - filled, '-') + "] ";
  char pct[8];
  std::snprintf(pct, sizeof pct, "%3d%%", static_cast<int>(std::floor(fraction * 100 + 1e-9)));
  s += pct;
  if (!detail.empty()) s += "  " + std::string(detail);
  return s;
}

void ProgressBar::update(double fraction, std::string_view detail) {
  if (!enabled_ || finished_) return;
  auto now = std::chrono::steady_clock::now();
  if (drawn_ && fraction < 1 && std::chrono::duration<double>(now - last_).count() < min_interval_)
    return;
  std::string line = render(label_, fraction, detail);
  std::size_t len = line.size();
  if (len < last_length_) line += std::string(last_length_ - len, ' ');
  std::fprintf(out_, "\r%s", line.c_str());
  std::fflush(out_);
  last_length_ = len, last_ = now, drawn_ = true;
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (!enabled_ || !drawn_) return;
  std::fprintf(out_, "\r%s\r", std::string(last_length_, ' ').c_str());
  std::fflush(out_);
}

}  // namespace vrpc
