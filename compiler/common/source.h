// Source text with line tables: the thing diagnostics point into.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace vrpc {

/// A half-open byte range [begin, end) into one SourceFile's text.
struct Span {
  std::uint32_t begin = 0;  ///< first byte of the span
  std::uint32_t end = 0;    ///< one past the last byte (end == begin: a point)
};

/// A 1-based line and column; columns count Unicode code points, not bytes,
/// so a caret lines up under `□` or `𝒰` on a terminal.
struct LineCol {
  std::uint32_t line = 1;  ///< 1-based line number
  std::uint32_t col = 1;   ///< 1-based column in code points
};

/// An immutable named text (a file, or `<formula>` for a command-line
/// formula) with a table of line starts, shared by every diagnostic that
/// points into it.
class SourceFile {
 public:
  /// Wraps `text` under the display name `path`.
  SourceFile(std::string path, std::string text);

  /// Reads a file; throws std::runtime_error naming the path when it cannot.
  static std::shared_ptr<const SourceFile> read(const std::string& path);

  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }

  /// Line and column of a byte offset (clamped to the text).
  LineCol line_col(std::uint32_t offset) const;
  /// The text of a 1-based line, without its newline.
  std::string_view line_text(std::uint32_t line) const;
  /// Number of lines (a final line without newline counts).
  std::uint32_t line_count() const { return static_cast<std::uint32_t>(line_starts_.size()); }

 private:
  std::string path_;
  std::string text_;
  std::vector<std::uint32_t> line_starts_;
};

/// Number of Unicode code points in a UTF-8 string (continuation bytes skipped).
std::uint32_t utf8_length(std::string_view s);

}  // namespace vrpc
