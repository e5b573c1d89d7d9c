#include "compiler/common/diagnostic.h"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace vrpc {

Diagnostic& Diagnostics::error(std::shared_ptr<const SourceFile> file, Span span,
                               std::string message) {
  list_.push_back({Severity::kError, std::move(message), std::move(file), span, {}, {}});
  return list_.back();
}

Diagnostic& Diagnostics::warning(std::shared_ptr<const SourceFile> file, Span span,
                                 std::string name, std::string message) {
  list_.push_back(
      {Severity::kWarning, std::move(message), std::move(file), span, std::move(name), {}});
  return list_.back();
}

void Diagnostics::append(const Diagnostics& other) {
  list_.insert(list_.end(), other.list_.begin(), other.list_.end());
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::size_t Diagnostics::error_count() const {
  return std::count_if(list_.begin(), list_.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::kError; });
}

namespace {

const char* severity_word(Severity s) {
  switch (s) {
    case Severity::kError: return "error";
    case Severity::kWarning: return "warning";
    case Severity::kNote: return "note";
  }
  return "error";
}

const char* severity_color(Severity s) {
  switch (s) {
    case Severity::kError: return "\033[1;31m";
    case Severity::kWarning: return "\033[1;35m";
    case Severity::kNote: return "\033[1;36m";
  }
  return "";
}

}  // namespace

void render(std::ostream& out, const Diagnostic& d, const RenderOptions& opts) {
  const char* bold = opts.color ? "\033[1m" : "";
  const char* reset = opts.color ? "\033[0m" : "";
  out << bold << "vrpc: ";
  if (d.file) {
    LineCol lc = d.file->line_col(d.span.begin);
    out << d.file->path() << ':' << lc.line << ':' << lc.col << ": ";
  }
  out << reset << (opts.color ? severity_color(d.severity) : "") << severity_word(d.severity)
      << ": " << reset << bold << d.message << reset;
  if (!d.name.empty()) out << " [-W" << d.name << ']';
  out << '\n';
  if (d.file && !d.file->text().empty()) {
    LineCol lc = d.file->line_col(d.span.begin);
    std::string_view line = d.file->line_text(lc.line);
    out << "  " << line << '\n';
    // The caret line keeps the source's tabs so it lines up.
    std::string pad;
    std::uint32_t col = 1;
    for (std::size_t i = 0; i < line.size() && col < lc.col; ++i) {
      unsigned char c = static_cast<unsigned char>(line[i]);
      if ((c & 0xC0) == 0x80) continue;
      pad += (c == '\t') ? '\t' : ' ';
      ++col;
    }
    // The run covers the span on this line (at least one caret).
    LineCol le = d.file->line_col(d.span.end);
    std::uint32_t width = 1;
    if (le.line == lc.line && le.col > lc.col) width = le.col - lc.col;
    else if (le.line > lc.line && utf8_length(line) + 1 > lc.col)
      width = utf8_length(line) + 1 - lc.col;  // (the shown line drops trailing '\r's)
    out << "  " << pad << (opts.color ? "\033[1;32m" : "") << '^' << std::string(width - 1, '~')
        << reset << '\n';
  }
  for (const Diagnostic& n : d.notes) render(out, n, opts);
}

void render(std::ostream& out, const Diagnostics& ds, const RenderOptions& opts) {
  for (const Diagnostic& d : ds) {
    if (d.severity == Severity::kWarning &&
        std::find(opts.disabled.begin(), opts.disabled.end(), d.name) != opts.disabled.end())
      continue;
    render(out, d, opts);
  }
}

std::string render_to_string(const Diagnostics& ds, const RenderOptions& opts) {
  std::ostringstream ss;
  render(ss, ds, opts);
  return ss.str();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = SIZE_MAX;
  // One- and two-letter words (region `E`) have too many neighbours to guess.
  if (word.size() < 3) return best;
  std::size_t limit = std::min<std::size_t>(2, std::max<std::size_t>(1, word.size() / 2));
  for (const std::string& c : candidates) {
    std::size_t d = edit_distance(word, c);
    if (d > 0 && d <= limit && d < best_d) best = c, best_d = d;
  }
  return best;
}

}  // namespace vrpc
