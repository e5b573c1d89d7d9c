// Diagnostics as data: parsers and passes return them, one renderer prints them.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "compiler/common/source.h"

namespace vrpc {

/// How bad a diagnostic is.
enum class Severity { kError, kWarning, kNote };

/// One located message. `file` may be null for messages about no file
/// (a bad command-line value); then only "vrpc: error: message" is printed.
struct Diagnostic {
  Severity severity = Severity::kError;      ///< error, warning or note
  std::string message;                       ///< one line, no trailing period
  std::shared_ptr<const SourceFile> file;    ///< the text the span points into
  Span span;                                 ///< where; a point when begin == end
  std::string name;                          ///< warning name (switchable), empty for errors
  std::vector<Diagnostic> notes;             ///< follow-up notes ("did you mean", "defined here")
};

/// An ordered list of diagnostics a pass produced.
class Diagnostics {
 public:
  /// Adds an error at `span` of `file` and returns it for notes to be attached.
  Diagnostic& error(std::shared_ptr<const SourceFile> file, Span span, std::string message);
  /// Adds a named warning (e.g. "implied-conjunct").
  Diagnostic& warning(std::shared_ptr<const SourceFile> file, Span span, std::string name,
                      std::string message);
  /// Appends every diagnostic of `other`.
  void append(const Diagnostics& other);

  bool has_errors() const;
  std::size_t error_count() const;
  bool empty() const { return list_.empty(); }
  const std::vector<Diagnostic>& list() const { return list_; }
  auto begin() const { return list_.begin(); }
  auto end() const { return list_.end(); }

 private:
  std::vector<Diagnostic> list_;
};

/// Options for rendering.
struct RenderOptions {
  bool color = false;                     ///< ANSI colours (only on a terminal)
  std::vector<std::string> disabled;      ///< warning names not to print
};

/// Prints one diagnostic in the form
///   vrpc: file:line:col: error: message
///     <source line>
///     ^~~~~
/// followed by its notes, each rendered the same way.
void render(std::ostream& out, const Diagnostic& d, const RenderOptions& opts = {});
/// Prints every diagnostic of the list that is not disabled.
void render(std::ostream& out, const Diagnostics& ds, const RenderOptions& opts = {});
/// Renders to a string (tests compare against golden text).
std::string render_to_string(const Diagnostics& ds, const RenderOptions& opts = {});

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The candidate closest to `word` within a distance that makes sense for
/// its length (at most 2, and under half its length), or "" if none or if
/// the word has fewer than 3 characters.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace vrpc
