// The mission-language lexer: text -> tokens + comments, with located errors.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/common/diagnostic.h"
#include "compiler/spec/token.h"

namespace vrpc::spec {

/// What is being lexed.
enum class LexMode {
  kMission,  ///< a .mission file: newlines are tokens, `mission map let task` are keywords
  kFormula,  ///< a bare formula: newlines are spaces, no item keywords
};

/// A `#` or `//` comment, kept for the formatter.
struct Comment {
  Span span;                 ///< from the marker to the end of the line (newline excluded)
  std::string text;          ///< the comment as written, trailing spaces removed
  std::uint32_t line = 1;    ///< its 1-based line
  bool after_token = false;  ///< a token precedes it on its line (a trailing comment)
};

/// The result of lexing one source.
struct LexResult {
  std::vector<Token> tokens;        ///< ends with exactly one kEof
  std::vector<Comment> comments;    ///< in source order
  std::vector<bool> content_lines;  ///< [line] true when the line has a token or a comment
  bool unicode = false;             ///< some operator was spelled in Unicode
};

/// Splits `src` into tokens. Errors (invalid UTF-8, unexpected characters,
/// bad quoted names) go to `diags`, at most one per line, and leave a
/// Tok::kError token in the stream so that the parser skips the item.
///
/// Words follow Spot's rule for glued operators: a word made only of
/// F/G/X letters is that sequence of unary operators; a word that starts
/// with a run of F/G/X followed by a character that is not an uppercase
/// letter is those operators applied to the rest (`GFa` = `G F a`); any
/// other word is a name (`FA`, `XRay`; but `Xray` is `X ray`).
/// The word right after `let` or `mission` is always a plain name.
LexResult lex(const std::shared_ptr<const SourceFile>& src, LexMode mode, Diagnostics& diags);

/// Decodes one UTF-8 code point at `s[i]`; returns its byte length, or 0
/// when the bytes there are not valid UTF-8 (overlong, surrogate, truncated).
std::size_t decode_utf8(std::string_view s, std::size_t i, char32_t& cp);

}  // namespace vrpc::spec
