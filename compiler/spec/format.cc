#include "compiler/spec/format.h"

#include "compiler/ltl/print.h"
#include "compiler/spec/parse.h"

namespace vrpc::spec {

namespace {

using ast::Expr;
using ast::ExprKind;
using ast::Notation;

int level(ExprKind k) {
  switch (k) {
    case ExprKind::kImplies:
    case ExprKind::kEquiv:
      return 1;
    case ExprKind::kOr:
      return 2;
    case ExprKind::kXor:
      return 3;
    case ExprKind::kAnd:
      return 4;
    case ExprKind::kU:
    case ExprKind::kR:
    case ExprKind::kW:
    case ExprKind::kM:
      return 5;
    case ExprKind::kNot:
    case ExprKind::kX:
    case ExprKind::kF:
    case ExprKind::kG:
      return 6;
    default:
      return 7;
  }
}

const char* symbol(ExprKind k, Notation n) {
  bool u = n == Notation::kUnicode;
  switch (k) {
    case ExprKind::kTrue:
      return u ? "⊤" : "true";
    case ExprKind::kFalse:
      return u ? "⊥" : "false";
    case ExprKind::kNot:
      return u ? "¬" : "!";
    case ExprKind::kX:
      return u ? "○" : "X";
    case ExprKind::kF:
      return u ? "◇" : "F";
    case ExprKind::kG:
      return u ? "□" : "G";
    case ExprKind::kAnd:
      return u ? "∧" : "&";
    case ExprKind::kOr:
      return u ? "∨" : "|";
    case ExprKind::kXor:
      return u ? "⊕" : "xor";
    case ExprKind::kImplies:
      return u ? "→" : "->";
    case ExprKind::kEquiv:
      return u ? "↔" : "<->";
    case ExprKind::kU:
      return u ? "𝒰" : "U";
    case ExprKind::kR:
      return u ? "ℛ" : "R";
    case ExprKind::kW:
      return u ? "𝒲" : "W";
    case ExprKind::kM:
      return u ? "ℳ" : "M";
    default:
      return "?";
  }
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string name_text(const std::string& name) {
  bool reserved = name == "mission" || name == "map" || name == "let" || name == "task";
  return !reserved && ltl::is_bare_ap_name(name) ? name : quote(name);
}

class Printer {
 public:
  explicit Printer(Notation n) : n_(n) {}

  void print(const Expr& e, bool compact) {
    switch (e.kind) {
      case ExprKind::kTrue:
      case ExprKind::kFalse:
        out += symbol(e.kind, n_);
        return;
      case ExprKind::kName:
        out += name_text(e.name);
        return;
      case ExprKind::kRef:
        out += "$" + e.name;
        return;
      case ExprKind::kObject:
        out += e.name;
        out += "^{";
        print(*e.kids[0], true);
        out += "}";
        return;
      case ExprKind::kNot:
      case ExprKind::kX:
      case ExprKind::kF:
      case ExprKind::kG: {
        out += symbol(e.kind, n_);
        const Expr& k = *e.kids[0];
        bool parens = level(k.kind) < 6;
        if (n_ == Notation::kAscii && e.kind != ExprKind::kNot && !parens) out += ' ';
        child(k, parens, compact);
        return;
      }
      case ExprKind::kAnd:
      case ExprKind::kOr:
        for (std::size_t i = 0; i < e.kids.size(); ++i) {
          if (i) op(e.kind, compact);
          child(*e.kids[i], level(e.kids[i]->kind) < level(e.kind), compact);
        }
        return;
      case ExprKind::kXor:
        child(*e.kids[0], level(e.kids[0]->kind) < 3, compact);
        op(e.kind, compact);
        child(*e.kids[1], level(e.kids[1]->kind) <= 3, compact);
        return;
      default: {
        int l = level(e.kind);
        child(*e.kids[0], level(e.kids[0]->kind) <= l, compact);
        op(e.kind, compact);
        child(*e.kids[1], level(e.kids[1]->kind) <= l, compact);
        return;
      }
    }
  }

  std::string out;

 private:
  void op(ExprKind k, bool compact) {
    bool word = n_ == Notation::kAscii && k == ExprKind::kXor;
    if (!compact || word) out += ' ';
    out += symbol(k, n_);
    if (!compact || word) out += ' ';
  }

  void child(const Expr& e, bool parens, bool compact) {
    if (parens) out += '(';
    print(e, compact);
    if (parens) out += ')';
  }

  Notation n_;
};

void emit_comments(std::string& out, const std::vector<ast::CommentLine>& cs) {
  for (const ast::CommentLine& c : cs) {
    if (c.blank_before && !out.empty()) out += '\n';
    out += c.text;
    out += '\n';
  }
}

}  // namespace

std::string format_expr(const ast::Expr& e, ast::Notation notation) {
  Printer p(notation);
  p.print(e, false);
  return p.out;
}

std::string format_file(const ast::File& file) {
  std::string out;
  auto emit = [&](const ast::Item& it) {
    emit_comments(out, it.leading);
    if (it.blank_before && !out.empty()) out += '\n';
    switch (it.kind) {
      case ast::ItemKind::kMission:
        out += "mission " + it.name;
        break;
      case ast::ItemKind::kMap:
        out += "map " + quote(it.name);
        break;
      case ast::ItemKind::kLet:
        out += "let " + it.name + " = ";
        if (it.formula) out += format_expr(*it.formula, file.notation);
        break;
      case ast::ItemKind::kTask:
        out += "task ";
        if (it.formula) out += format_expr(*it.formula, file.notation);
        break;
    }
    if (!it.trailing.empty()) out += "  " + it.trailing;
    out += '\n';
  };
  for (ast::ItemKind k :
       {ast::ItemKind::kMission, ast::ItemKind::kMap, ast::ItemKind::kLet, ast::ItemKind::kTask})
    for (const ast::Item& it : file.items)
      if (it.kind == k) emit(it);
  emit_comments(out, file.trailing);
  return out;
}

std::string format_mission(const Mission& m) {
  return format_file(*m.syntax);
}

}  // namespace vrpc::spec
