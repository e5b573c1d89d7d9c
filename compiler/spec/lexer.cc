#include "compiler/spec/lexer.h"

#include <array>
#include <cstdio>
#include <string_view>

namespace vrpc::spec {

std::size_t decode_utf8(std::string_view s, std::size_t i, char32_t& cp) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char c = byte(i);
  std::size_t len;
  char32_t min;
  if (c < 0x80) {
    cp = c;
    return 1;
  } else if ((c & 0xE0) == 0xC0) {
    len = 2, cp = c & 0x1F, min = 0x80;
  } else if ((c & 0xF0) == 0xE0) {
    len = 3, cp = c & 0x0F, min = 0x800;
  } else if ((c & 0xF8) == 0xF0) {
    len = 4, cp = c & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  if (i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return len;
}

namespace {

struct Spelling {
  std::string_view text;
  Tok kind;
};

// Longest spellings first where one is a prefix of another.
constexpr std::array<Spelling, 22> kAsciiOps = {{
    {"<-->", Tok::kEquiv},  {"<->", Tok::kEquiv},  {"<=>", Tok::kEquiv},  {"<>", Tok::kF},
    {"-->", Tok::kImplies}, {"->", Tok::kImplies}, {"=>", Tok::kImplies}, {"&&", Tok::kAnd},
    {"&", Tok::kAnd},       {"/\\", Tok::kAnd},    {"||", Tok::kOr},      {"|", Tok::kOr},
    {"\\/", Tok::kOr},      {"!", Tok::kNot},      {"~", Tok::kNot},      {"[]", Tok::kG},
    {"(", Tok::kLParen},    {")", Tok::kRParen},   {"{", Tok::kLBrace},   {"}", Tok::kRBrace},
    {"^", Tok::kCaret},     {"=", Tok::kEquals},
}};

struct UnicodeOp {
  char32_t cp;
  Tok kind;
};

constexpr std::array<UnicodeOp, 21> kUnicodeOps = {{
    {U'□', Tok::kG},     {U'◇', Tok::kF},       {U'◊', Tok::kF},       {U'○', Tok::kX},
    {U'◯', Tok::kX},     {U'¬', Tok::kNot},     {U'∧', Tok::kAnd},     {U'∨', Tok::kOr},
    {U'⊕', Tok::kXor},   {U'→', Tok::kImplies}, {U'⟶', Tok::kImplies}, {U'⇒', Tok::kImplies},
    {U'↔', Tok::kEquiv}, {U'⟷', Tok::kEquiv},   {U'⇔', Tok::kEquiv},   {U'𝒰', Tok::kU},
    {U'ℛ', Tok::kR},     {U'𝒲', Tok::kW},       {U'ℳ', Tok::kM},       {U'⊤', Tok::kTrue},
    {U'⊥', Tok::kFalse},
}};

bool is_word_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_word_char(char c) {
  return is_word_start(c) || (c >= '0' && c <= '9');
}
bool is_fgx(char c) {
  return c == 'F' || c == 'G' || c == 'X';
}

Tok formula_keyword(std::string_view w) {
  if (w == "true") return Tok::kTrue;
  if (w == "false") return Tok::kFalse;
  if (w == "xor") return Tok::kXor;
  if (w == "U") return Tok::kU;
  if (w == "R" || w == "V") return Tok::kR;
  if (w == "W") return Tok::kW;
  if (w == "M") return Tok::kM;
  return Tok::kWord;
}

Tok item_keyword(std::string_view w) {
  if (w == "mission") return Tok::kMission;
  if (w == "map") return Tok::kMap;
  if (w == "let") return Tok::kLet;
  if (w == "task") return Tok::kTask;
  return Tok::kWord;
}

std::string hex_byte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", c);
  return buf;
}

std::string describe_char(char32_t cp, std::string_view bytes) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(cp));
  if (cp < 0x20 || cp == 0x7F) return buf;
  return "'" + std::string(bytes) + "' (" + buf + ")";
}

class Lexer {
 public:
  Lexer(const std::shared_ptr<const SourceFile>& src, LexMode mode, Diagnostics& diags)
      : src_(src), text_(src->text()), mode_(mode), diags_(diags) {}

  LexResult run() {
    out_.content_lines.assign(src_->line_count() + 2, false);
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0)
      pos_ = line_start_ = 3;  // a UTF-8 byte order mark
    while (pos_ < text_.size()) step();
    Token eof;
    eof.kind = Tok::kEof;
    eof.span = {static_cast<std::uint32_t>(text_.size()), static_cast<std::uint32_t>(text_.size())};
    eof.line = line_;
    eof.first_on_line = !line_has_token_;
    out_.tokens.push_back(eof);
    return std::move(out_);
  }

 private:
  void step() {
    char c = text_[pos_];
    if (c == '\n') {
      if (mode_ == LexMode::kMission) emit(Tok::kNewline, pos_, pos_ + 1);
      ++pos_;
      ++line_;
      line_start_ = pos_;
      line_has_token_ = false;
      return;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
      return;
    }
    if (c == '#' || (c == '/' && peek(1) == '/')) return comment();
    if (c == '"') return quoted();
    if (c == '$') return reference();
    if (is_word_start(c)) return word();
    if (c >= '0' && c <= '9') return number();
    for (const Spelling& s : kAsciiOps) {
      if (s.text[0] == c && std::string_view(text_).substr(pos_, s.text.size()) == s.text) {
        emit(s.kind, pos_, pos_ + s.text.size());
        pos_ += s.text.size();
        return;
      }
    }
    char32_t cp;
    std::size_t len = decode_utf8(text_, pos_, cp);
    if (len == 0) {
      error(pos_, pos_ + 1, "invalid UTF-8 byte " + hex_byte(static_cast<unsigned char>(c)));
      pos_ += 1;
      return;
    }
    for (const UnicodeOp& u : kUnicodeOps) {
      if (u.cp == cp) {
        emit(u.kind, pos_, pos_ + len).unicode = true;
        out_.unicode = true;
        pos_ += len;
        return;
      }
    }
    error(pos_, pos_ + len,
          "unexpected character " + describe_char(cp, std::string_view(text_).substr(pos_, len)));
    pos_ += len;
  }

  char peek(std::size_t k) const { return pos_ + k < text_.size() ? text_[pos_ + k] : '\0'; }

  Token& emit(Tok kind, std::size_t b, std::size_t e) {
    Token t;
    t.kind = kind;
    t.span = {static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e)};
    t.text = text_.substr(b, e - b);
    t.line = line_;
    t.first_on_line = !line_has_token_;
    t.at_column_1 = b == line_start_;
    if (kind != Tok::kNewline) {
      line_has_token_ = true;
      out_.content_lines[line_] = true;
    }
    out_.tokens.push_back(std::move(t));
    return out_.tokens.back();
  }

  /// Reports a lexical error (one per line) and leaves an error token.
  void error(std::size_t b, std::size_t e, std::string message) {
    if (error_line_ != line_) {
      diags_.error(src_, {static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e)},
                   std::move(message));
      error_line_ = line_;
    }
    emit(Tok::kError, b, e);
  }

  void comment() {
    std::size_t b = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') {
      char32_t cp;
      std::size_t len = decode_utf8(text_, pos_, cp);
      if (len == 0) {
        if (error_line_ != line_) {
          diags_.error(src_,
                       {static_cast<std::uint32_t>(pos_), static_cast<std::uint32_t>(pos_ + 1)},
                       "invalid UTF-8 byte " + hex_byte(static_cast<unsigned char>(text_[pos_])));
          error_line_ = line_;
        }
        len = 1;
      }
      pos_ += len;
    }
    std::size_t e = pos_;
    std::size_t t = e;
    while (t > b && (text_[t - 1] == ' ' || text_[t - 1] == '\t' || text_[t - 1] == '\r')) --t;
    Comment c;
    c.span = {static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e)};
    c.text = text_.substr(b, t - b);
    c.line = line_;
    c.after_token = line_has_token_;
    out_.comments.push_back(std::move(c));
    out_.content_lines[line_] = true;
  }

  void quoted() {
    std::size_t b = pos_++;
    std::string value;
    while (true) {
      if (pos_ >= text_.size() || text_[pos_] == '\n') {
        error(b, pos_, "unterminated quoted name; expected '\"' before end of line");
        return;
      }
      char c = text_[pos_];
      if (c == '"') break;
      if (c == '\\') {
        char n = peek(1);
        if (n == '"' || n == '\\') {
          value += n;
          pos_ += 2;
          continue;
        }
        std::size_t e = pos_ + 1;
        char32_t cp;
        std::size_t len = pos_ + 1 < text_.size() && text_[pos_ + 1] != '\n'
                              ? decode_utf8(text_, pos_ + 1, cp)
                              : 0;
        e += len;
        error(pos_, e,
              "unknown escape '" + text_.substr(pos_, e - pos_) +
                  "' in a quoted name; only \\\" and \\\\ are allowed");
        skip_to_quote_end();
        return;
      }
      char32_t cp;
      std::size_t len = decode_utf8(text_, pos_, cp);
      if (len == 0) {
        error(pos_, pos_ + 1, "invalid UTF-8 byte " + hex_byte(static_cast<unsigned char>(c)));
        skip_to_quote_end();
        return;
      }
      value.append(text_, pos_, len);
      pos_ += len;
    }
    ++pos_;  // closing quote
    if (value.empty()) {
      error(b, pos_, "empty quoted name \"\"; a proposition needs a name");
      return;
    }
    emit(Tok::kString, b, pos_).value = std::move(value);
  }

  /// After an error inside a quoted name: skip to its closing quote (or the line end).
  void skip_to_quote_end() {
    while (pos_ < text_.size() && text_[pos_] != '\n') {
      if (text_[pos_] == '\\' && pos_ + 1 < text_.size() && text_[pos_ + 1] != '\n') {
        pos_ += 2;
        continue;
      }
      if (text_[pos_++] == '"') return;
    }
  }

  void reference() {
    std::size_t b = pos_++;
    std::size_t e = pos_;
    if (e < text_.size() && is_word_start(text_[e])) {
      while (e < text_.size() && is_word_char(text_[e])) ++e;
      emit(Tok::kRef, b, e).value = text_.substr(b + 1, e - b - 1);
      pos_ = e;
      return;
    }
    error(b, b + 1, "expected a definition name after '$'");
  }

  void word() {
    std::size_t b = pos_;
    std::size_t e = pos_;
    while (e < text_.size() && is_word_char(text_[e])) ++e;
    std::string_view w = std::string_view(text_).substr(b, e - b);
    bool raw = !out_.tokens.empty() && line_has_token_ &&
               (out_.tokens.back().kind == Tok::kLet || out_.tokens.back().kind == Tok::kMission);
    if (!raw) {
      Tok k = mode_ == LexMode::kMission ? item_keyword(w) : Tok::kWord;
      if (k == Tok::kWord) k = formula_keyword(w);
      if (k != Tok::kWord) {
        emit(k, b, e);
        pos_ = e;
        return;
      }
      // Spot's glued operators: a run of F/G/X not followed by an uppercase letter.
      std::size_t run = 0;
      while (run < w.size() && is_fgx(w[run])) ++run;
      if (run > 0 && (run == w.size() || !(w[run] >= 'A' && w[run] <= 'Z'))) {
        for (std::size_t i = 0; i < run; ++i)
          emit(w[i] == 'F' ? Tok::kF : w[i] == 'G' ? Tok::kG : Tok::kX, b + i, b + i + 1);
        pos_ = b + run;  // the rest lexes again: `GFa` -> G, F, then `a`
        return;
      }
    }
    emit(Tok::kWord, b, e).value = std::string(w);
    pos_ = e;
  }

  void number() {
    std::size_t b = pos_;
    std::size_t e = pos_;
    while (e < text_.size() && text_[e] >= '0' && text_[e] <= '9') ++e;
    std::string_view n = std::string_view(text_).substr(b, e - b);
    emit(n == "1" ? Tok::kTrue : n == "0" ? Tok::kFalse : Tok::kNumber, b, e);
    pos_ = e;
  }

  std::shared_ptr<const SourceFile> src_;
  const std::string& text_;
  LexMode mode_;
  Diagnostics& diags_;
  LexResult out_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  std::uint32_t line_ = 1;
  std::uint32_t error_line_ = 0;
  bool line_has_token_ = false;
};

}  // namespace

LexResult lex(const std::shared_ptr<const SourceFile>& src, LexMode mode, Diagnostics& diags) {
  return Lexer(src, mode, diags).run();
}

}  // namespace vrpc::spec
