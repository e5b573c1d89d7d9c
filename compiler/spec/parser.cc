#include "compiler/spec/parser.h"

#include <algorithm>
#include <cctype>

#include "compiler/spec/lexer.h"

namespace vrpc::spec {

namespace {

using ast::Expr;
using ast::ExprKind;
using ast::ExprPtr;

/// Thrown after an error has been reported, to unwind to the item level.
struct Abort {};

ExprKind unary_kind(Tok t) {
  switch (t) {
    case Tok::kNot:
      return ExprKind::kNot;
    case Tok::kX:
      return ExprKind::kX;
    case Tok::kF:
      return ExprKind::kF;
    default:
      return ExprKind::kG;
  }
}

ExprKind temporal_kind(Tok t) {
  switch (t) {
    case Tok::kU:
      return ExprKind::kU;
    case Tok::kR:
      return ExprKind::kR;
    case Tok::kW:
      return ExprKind::kW;
    default:
      return ExprKind::kM;
  }
}

bool is_unary(Tok t) {
  return t == Tok::kNot || t == Tok::kX || t == Tok::kF || t == Tok::kG;
}
bool is_temporal(Tok t) {
  return t == Tok::kU || t == Tok::kR || t == Tok::kW || t == Tok::kM;
}

class Parser {
 public:
  Parser(const std::shared_ptr<const SourceFile>& src, LexMode mode, Diagnostics& diags)
      : src_(src), mode_(mode), diags_(diags), lex_(lex(src, mode, diags)) {}

  ast::File file() {
    ast::File out;
    out.notation = lex_.unicode ? ast::Notation::kUnicode : ast::Notation::kAscii;
    while (true) {
      skip_newlines();
      const Token& t = peek();
      if (t.kind == Tok::kEof) break;
      if (is_item_keyword(t.kind)) {
        item(out);
        continue;
      }
      if (t.kind != Tok::kError) {
        Diagnostic& d = diags_.error(src_, t.span,
                                     "expected 'mission', 'map', 'let' or 'task' at the start "
                                     "of a line, found " +
                                         describe(t));
        if (t.kind == Tok::kWord) suggest_keyword(d, t);
      }
      ++pos_;
      sync();
    }
    attach_comments(out);
    return out;
  }

  ExprPtr expr(bool* unicode) {
    if (unicode) *unicode = lex_.unicode;
    try {
      ExprPtr e = implication();
      const Token& t = peek();
      if (t.kind != Tok::kEof) fail_found(t, "expected a binary operator or end of input, found ");
      return e;
    } catch (const Abort&) {
      return nullptr;
    }
  }

 private:
  // ---- token stream ----
  const Token& peek() const { return lex_.tokens[pos_]; }
  const Token& next() {
    const Token& t = lex_.tokens[pos_];
    if (t.kind != Tok::kEof) ++pos_;
    last_ = &t;
    return t;
  }
  void skip_newlines() {
    while (peek().kind == Tok::kNewline) ++pos_;
  }

  std::string describe(const Token& t) const {
    switch (t.kind) {
      case Tok::kEof:
        return mode_ == LexMode::kFormula ? "end of input" : "end of file";
      case Tok::kNewline:
        return "end of line";
      case Tok::kWord:
        return "name '" + t.text + "'";
      case Tok::kString:
        return "quoted name " + t.text;
      case Tok::kNumber:
        return "number '" + t.text + "'";
      case Tok::kMission:
      case Tok::kMap:
      case Tok::kLet:
      case Tok::kTask:
        return "keyword '" + t.text + "'";
      default:
        return "'" + t.text + "'";
    }
  }

  std::string where(Span s) const {
    LineCol lc = src_->line_col(s.begin);
    return std::to_string(lc.line) + ":" + std::to_string(lc.col);
  }

  [[noreturn]] void fail(Span s, std::string message) {
    diags_.error(src_, s, std::move(message));
    throw Abort{};
  }
  /// Reports "<what><description of t>" at t, unless t is a lexical error
  /// (already reported).
  [[noreturn]] void fail_found(const Token& t, const std::string& what) {
    if (t.kind == Tok::kError) throw Abort{};
    fail(t.span, what + describe(t));
  }

  void suggest_keyword(Diagnostic& d, const Token& t) {
    static const std::vector<std::string> kKeywords = {"mission", "map", "let", "task"};
    std::string lower = t.text;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string best = std::find(kKeywords.begin(), kKeywords.end(), lower) != kKeywords.end()
                           ? lower
                           : closest_match(t.text, kKeywords);
    if (!best.empty())
      d.notes.push_back({Severity::kNote, "did you mean '" + best + "'?", src_, t.span, {}, {}});
  }

  /// Skips to the next line that starts with an item keyword or with a
  /// name in column 1 (the current token counts when it is one).
  void sync() {
    while (true) {
      const Token& t = peek();
      if (t.kind == Tok::kEof) return;
      if (t.first_on_line && (is_item_keyword(t.kind) || (t.kind == Tok::kWord && t.at_column_1)))
        return;
      ++pos_;
    }
  }

  // ---- items ----
  void item(ast::File& out) {
    const Token& kw = next();
    ast::Item it;
    it.keyword_span = kw.span;
    it.first_line = it.last_line = kw.line;
    it.span = kw.span;
    bool has_formula = false;
    try {
      switch (kw.kind) {
        case Tok::kMission: {
          it.kind = ast::ItemKind::kMission;
          const Token& t = peek();
          if (t.kind != Tok::kWord)
            fail_found(t, "expected a mission name after 'mission', found ");
          it.name = next().value;
          it.name_span = t.span;
          break;
        }
        case Tok::kMap: {
          it.kind = ast::ItemKind::kMap;
          const Token& t = peek();
          if (t.kind != Tok::kString)
            fail_found(t,
                       "expected a quoted map path after 'map' (map \"../maps/x.yaml\"), found ");
          it.name = next().value;
          it.name_span = t.span;
          break;
        }
        case Tok::kLet: {
          it.kind = ast::ItemKind::kLet;
          const Token& t = peek();
          if (t.kind != Tok::kWord) fail_found(t, "expected a definition name after 'let', found ");
          it.name = next().value;
          it.name_span = t.span;
          const Token& eq = peek();
          if (eq.kind != Tok::kEquals)
            fail_found(eq, "expected '=' after 'let " + it.name + "', found ");
          next();
          has_formula = true;
          break;
        }
        default:
          it.kind = ast::ItemKind::kTask;
          has_formula = true;
          break;
      }
    } catch (const Abort&) {
      // A definition whose name was read still counts as defined (no
      // "unknown definition" cascade at its uses).
      if (it.kind == ast::ItemKind::kLet && !it.name.empty()) {
        finish_item(it);
        out.items.push_back(std::move(it));
      }
      sync();
      return;
    }
    if (has_formula) {
      try {
        it.formula = implication();
      } catch (const Abort&) {
        finish_item(it);
        out.items.push_back(std::move(it));
        sync();
        return;
      }
    }
    const Token& t = peek();
    if (t.kind != Tok::kNewline && t.kind != Tok::kEof) {
      try {
        if (has_formula) fail_found(t, "expected a binary operator or end of line, found ");
        fail_found(t, "expected end of line after '" +
                          src_->text().substr(it.span.begin, last_->span.end - it.span.begin) +
                          "', found ");
      } catch (const Abort&) {
        it.formula.reset();
        finish_item(it);
        if (has_formula) out.items.push_back(std::move(it));
        sync();
        return;
      }
    }
    finish_item(it);
    out.items.push_back(std::move(it));
  }

  void finish_item(ast::Item& it) {
    if (last_ && last_->span.end > it.span.begin) {
      it.span.end = last_->span.end;
      it.last_line = last_->line;
    }
  }

  // ---- formulas (precedence climbing, loosest first) ----

  /// Counts nesting on the way down; deeper than kMaxNesting is an error.
  struct Nest {
    Parser& p;
    Nest(Parser& parser, Span at) : p(parser) {
      if (++p.nesting_ > kMaxNesting) {
        --p.nesting_;
        p.too_deep(at);
      }
    }
    ~Nest() { --p.nesting_; }
  };

  [[noreturn]] void too_deep(Span at) {
    fail(at, "formula nested too deeply (more than " + std::to_string(kMaxNesting) + " levels)");
  }

  ExprPtr node(ExprKind k, Span op, std::vector<ExprPtr> kids) {
    auto e = std::make_unique<Expr>();
    e->kind = k;
    e->op_span = op;
    e->span = op;
    int depth = 0;
    for (const ExprPtr& c : kids) {
      e->span.begin = std::min(e->span.begin, c->span.begin);
      e->span.end = std::max(e->span.end, c->span.end);
      depth = std::max(depth, c->depth);
    }
    e->depth = depth + 1;
    e->kids = std::move(kids);
    if (e->depth > kMaxNesting) too_deep(op);
    return e;
  }

  ExprPtr binary(ExprKind k, Span op, ExprPtr a, ExprPtr b) {
    std::vector<ExprPtr> kids;
    kids.push_back(std::move(a));
    kids.push_back(std::move(b));
    return node(k, op, std::move(kids));
  }

  ExprPtr implication() {
    ExprPtr lhs = disjunction();
    Tok t = peek().kind;
    if (t != Tok::kImplies && t != Tok::kEquiv) return lhs;
    const Token& op = next();
    Nest nest(*this, op.span);
    ExprPtr rhs = implication();
    return binary(t == Tok::kImplies ? ExprKind::kImplies : ExprKind::kEquiv, op.span,
                  std::move(lhs), std::move(rhs));
  }

  ExprPtr disjunction() { return nary(Tok::kOr, ExprKind::kOr, &Parser::exclusive); }
  ExprPtr conjunction() { return nary(Tok::kAnd, ExprKind::kAnd, &Parser::temporal); }

  ExprPtr nary(Tok tok, ExprKind kind, ExprPtr (Parser::*operand)()) {
    ExprPtr first = (this->*operand)();
    if (peek().kind != tok) return first;
    Span op = peek().span;
    std::vector<ExprPtr> kids;
    kids.push_back(std::move(first));
    while (peek().kind == tok) {
      next();
      kids.push_back((this->*operand)());
    }
    return node(kind, op, std::move(kids));
  }

  ExprPtr exclusive() {
    ExprPtr lhs = conjunction();
    while (peek().kind == Tok::kXor) {
      Span op = next().span;
      ExprPtr rhs = conjunction();
      lhs = binary(ExprKind::kXor, op, std::move(lhs), std::move(rhs));
    }
    return lhs;
  }

  ExprPtr temporal() {
    ExprPtr lhs = unary();
    Tok t = peek().kind;
    if (!is_temporal(t)) return lhs;
    const Token& op = next();
    Nest nest(*this, op.span);
    ExprPtr rhs = temporal();
    return binary(temporal_kind(t), op.span, std::move(lhs), std::move(rhs));
  }

  ExprPtr unary() {
    if (mode_ == LexMode::kMission) skip_newlines();
    const Token& t = peek();
    if (!is_unary(t.kind)) return atom();
    next();
    Nest nest(*this, t.span);
    std::vector<ExprPtr> kids;
    kids.push_back(unary());
    return node(unary_kind(t.kind), t.span, std::move(kids));
  }

  ExprPtr leaf(ExprKind k, const Token& t, std::string name = {}) {
    auto e = std::make_unique<Expr>();
    e->kind = k;
    e->span = e->op_span = t.span;
    e->name = std::move(name);
    return e;
  }

  ExprPtr atom() {
    const Token& t = peek();
    ExprPtr e;
    switch (t.kind) {
      case Tok::kTrue:
        e = leaf(ExprKind::kTrue, next());
        break;
      case Tok::kFalse:
        e = leaf(ExprKind::kFalse, next());
        break;
      case Tok::kWord: {
        next();
        e = leaf(ExprKind::kName, t, t.value);
        if (peek().kind == Tok::kCaret) return object(std::move(e));
        return e;
      }
      case Tok::kString:
        e = leaf(ExprKind::kName, next(), t.value);
        break;
      case Tok::kRef:
        e = leaf(ExprKind::kRef, next(), t.value);
        break;
      case Tok::kLParen: {
        const Token& open = next();
        Nest nest(*this, open.span);
        e = implication();
        const Token& close = peek();
        if (close.kind != Tok::kRParen)
          fail_found(close, "expected ')' to close '(' at " + where(open.span) + ", found ");
        next();
        e->span = {open.span.begin, close.span.end};
        break;
      }
      default: {
        std::string after;
        if (last_) after = " after '" + last_->text + "'";
        fail_found(t, "expected a formula" + after + ", found ");
      }
    }
    if (peek().kind == Tok::kCaret)
      fail(peek().span, "a binding '^' must follow a plain object name, not '" +
                            src_->text().substr(e->span.begin, e->span.end - e->span.begin) + "'");
    return e;
  }

  /// `cls ^ region` or `cls ^ { formula }`; the binding's Boolean-ness is
  /// checked when lowering.
  ExprPtr object(ExprPtr cls) {
    const Token& caret = next();
    const Token& t = peek();
    ExprPtr binding;
    Span end;
    if (t.kind == Tok::kLBrace) {
      const Token& open = next();
      Nest nest(*this, open.span);
      binding = implication();
      const Token& close = peek();
      if (close.kind != Tok::kRBrace)
        fail_found(close, "expected '}' to close '{' at " + where(open.span) + ", found ");
      next();
      end = close.span;
    } else if (t.kind == Tok::kWord || t.kind == Tok::kString) {
      binding = leaf(ExprKind::kName, next(), t.value);
      end = t.span;
    } else {
      fail_found(t, "expected a region name or '{' after '^', found ");
    }
    auto e = std::make_unique<Expr>();
    e->kind = ExprKind::kObject;
    e->name = std::move(cls->name);
    e->op_span = cls->span;
    e->span = {cls->span.begin, end.end};
    e->depth = binding->depth + 1;
    e->kids.push_back(std::move(binding));
    (void)caret;
    if (peek().kind == Tok::kCaret)
      fail(peek().span, "a binding '^' must follow a plain object name, not '" +
                            src_->text().substr(e->span.begin, e->span.end - e->span.begin) + "'");
    return e;
  }

  // ---- comments ----
  bool blank_before(std::uint32_t line) const {
    if (line <= 1 || line - 1 >= lex_.content_lines.size() || lex_.content_lines[line - 1])
      return false;
    return first_content_line_ < line - 1;
  }

  void attach_comments(ast::File& out) {
    first_content_line_ = static_cast<std::uint32_t>(lex_.content_lines.size());
    for (std::uint32_t l = 1; l < lex_.content_lines.size(); ++l)
      if (lex_.content_lines[l]) {
        first_content_line_ = l;
        break;
      }
    std::size_t i = 0;  // first item that ends at or after the comment's line
    for (const Comment& c : lex_.comments) {
      while (i < out.items.size() && out.items[i].last_line < c.line) ++i;
      if (i < out.items.size() && out.items[i].first_line <= c.line) {
        ast::Item& it = out.items[i];
        if (c.line == it.last_line && c.after_token)
          it.trailing = c.text;
        else
          it.leading.push_back({c.text, false});
      } else if (i < out.items.size()) {
        out.items[i].leading.push_back({c.text, blank_before(c.line)});
      } else {
        out.trailing.push_back({c.text, blank_before(c.line)});
      }
    }
    for (ast::Item& it : out.items) it.blank_before = blank_before(it.first_line);
  }

  std::shared_ptr<const SourceFile> src_;
  LexMode mode_;
  Diagnostics& diags_;
  LexResult lex_;
  std::size_t pos_ = 0;
  const Token* last_ = nullptr;
  int nesting_ = 0;
  std::uint32_t first_content_line_ = 0;
};

}  // namespace

ast::File parse_file(const std::shared_ptr<const SourceFile>& src, Diagnostics& diags) {
  return Parser(src, LexMode::kMission, diags).file();
}

ast::ExprPtr parse_expr(const std::shared_ptr<const SourceFile>& src, Diagnostics& diags,
                        bool* unicode) {
  return Parser(src, LexMode::kFormula, diags).expr(unicode);
}

}  // namespace vrpc::spec
