#include "compiler/ltl/print.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <vector>

#include "compiler/common/flat_map.h"

namespace vrpc::ltl {

namespace {

/// Binding strength, loosest = 1.
int level(Op op) {
  switch (op) {
    case Op::kImplies:
    case Op::kEquiv: return 1;
    case Op::kOr: return 2;
    case Op::kXor: return 3;
    case Op::kAnd: return 4;
    case Op::kU:
    case Op::kR:
    case Op::kW:
    case Op::kM: return 5;
    case Op::kNot:
    case Op::kX:
    case Op::kF:
    case Op::kG: return 6;
    default: return 7;
  }
}

const char* symbol(Op op, Syntax s) {
  switch (s) {
    case Syntax::kSpot: return op_name(op);
    case Syntax::kUnicode:
      switch (op) {
        case Op::kFalse: return "⊥";
        case Op::kTrue: return "⊤";
        case Op::kNot: return "¬";
        case Op::kX: return "○";
        case Op::kF: return "◇";
        case Op::kG: return "□";
        case Op::kAnd: return "∧";
        case Op::kOr: return "∨";
        case Op::kXor: return "⊕";
        case Op::kImplies: return "→";
        case Op::kEquiv: return "↔";
        case Op::kU: return "𝒰";
        case Op::kR: return "ℛ";
        case Op::kW: return "𝒲";
        case Op::kM: return "ℳ";
        default: return "?";
      }
    case Syntax::kLatex:
      switch (op) {
        case Op::kFalse: return "\\bot";
        case Op::kTrue: return "\\top";
        case Op::kNot: return "\\lnot ";
        case Op::kX: return "\\bigcirc ";
        case Op::kF: return "\\lozenge ";
        case Op::kG: return "\\square ";
        case Op::kAnd: return "\\land";
        case Op::kOr: return "\\lor";
        case Op::kXor: return "\\oplus";
        case Op::kImplies: return "\\rightarrow";
        case Op::kEquiv: return "\\leftrightarrow";
        case Op::kU: return "\\mathbin{\\mathcal{U}}";
        case Op::kR: return "\\mathbin{\\mathcal{R}}";
        case Op::kW: return "\\mathbin{\\mathcal{W}}";
        case Op::kM: return "\\mathbin{\\mathcal{M}}";
        default: return "?";
      }
  }
  return "?";
}

bool is_keyword(const std::string& w) {
  return w == "true" || w == "false" || w == "xor" || w == "U" || w == "R" || w == "W" ||
         w == "M" || w == "V" || w == "F" || w == "G" || w == "X";
}

std::string latex_ap(const std::string& name) {
  std::string out = "\\mathit{";
  for (char c : name) {
    if (c == '_') out += "\\_";
    else out += c;
  }
  return out + "}";
}

/// Appends the text of `f` (its parentheses, if any, are the caller's).
void print(std::string& out, Formula f, Syntax s);

/// `ctx` is the binding level the context requires; 0 means top level. As
/// Spot does, a binary operand of a binary operator is always parenthesized.
void print_child(std::string& out, Formula f, Syntax s, int ctx) {
  if (level(f.kind()) < ctx || (ctx > 0 && ctx <= 6 && level(f.kind()) <= 5)) {
    out += s == Syntax::kLatex ? "\\left(" : "(";
    print(out, f, s);
    out += s == Syntax::kLatex ? "\\right)" : ")";
  } else {
    print(out, f, s);
  }
}

/// The printed text of formulas of at least kCachedLength nodes in Spot
/// syntax (state names repeat the same conjuncts from state to state; the
/// text of a formula does not depend on its context, parentheses aside,
/// which print_child adds), dropped when its texts exceed kCacheBytes.
struct PrintCache {
  static constexpr std::size_t kCachedLength = 4, kCacheBytes = std::size_t{1} << 20;
  FlatMap<std::uint32_t> index{256};  // formula id -> texts index
  std::vector<std::string> texts;
  std::size_t bytes = 0;
};

void print_node(std::string& out, Formula f, Syntax s);

void print(std::string& out, Formula f, Syntax s) {
  if (s != Syntax::kSpot || f.length() < PrintCache::kCachedLength) {
    print_node(out, f, s);
    return;
  }
  thread_local PrintCache cache;
  if (const std::uint32_t* i = cache.index.find(f.id())) {
    out += cache.texts[*i];
    return;
  }
  const std::size_t at = out.size();
  print_node(out, f, s);
  if (cache.bytes > PrintCache::kCacheBytes) {
    cache.index.clear(256);
    cache.texts.clear();
    cache.bytes = 0;
  }
  cache.index.try_emplace(f.id(), static_cast<std::uint32_t>(cache.texts.size()));
  cache.texts.emplace_back(out, at);
  cache.bytes += out.size() - at;
}

void print_node(std::string& out, Formula f, Syntax s) {
  Op op = f.kind();
  switch (op) {
    case Op::kTrue: out += s == Syntax::kSpot ? "1" : symbol(op, s); return;
    case Op::kFalse: out += s == Syntax::kSpot ? "0" : symbol(op, s); return;
    case Op::kAp:
      if (s == Syntax::kSpot)
        out += f.prop().spot_text;
      else
        out += ap_to_string(f.prop(), s);
      return;
    case Op::kNot:
    case Op::kX:
    case Op::kF:
    case Op::kG: {
      out += symbol(op, s);
      const std::size_t at = out.size();  // the operand is printed in place
      print_child(out, f[0], s, 6);
      if (s == Syntax::kSpot && op != Op::kNot) {
        // `GFa` re-lexes as G F a; `F Abc` must keep its space.
        unsigned char c = out.size() == at ? ' ' : static_cast<unsigned char>(out[at]);
        bool glue = c == '(' || c == '!' || c == '"' || c == '_' || std::islower(c) ||
                    std::isdigit(c) || f[0].kind() == Op::kX || f[0].kind() == Op::kF ||
                    f[0].kind() == Op::kG;
        if (!glue) out.insert(at, 1, ' ');
      }
      return;
    }
    case Op::kAnd:
    case Op::kOr: {
      int l = level(op);
      for (std::size_t i = 0; i < f.size(); ++i) {
        if (i) {
          out += ' ';
          out += symbol(op, s);
          out += ' ';
        }
        print_child(out, f[i], s, l + 1);
      }
      return;
    }
    default: {
      int l = level(op);
      print_child(out, f[0], s, l + 1);
      out += ' ';
      out += symbol(op, s);
      out += ' ';
      print_child(out, f[1], s, l + 1);
      return;
    }
  }
}

/// A Boolean binding printed with the operands of `&`, `|`, `xor` and `<->`
/// sorted by their text, so a proposition's name does not depend on the
/// order in which formulas were created.
std::string canonical_boolean(Formula f, Syntax s, bool nested) {
  switch (f.kind()) {
    case Op::kAp:
    case Op::kTrue:
    case Op::kFalse: return to_string(f, s);
    case Op::kNot: return std::string(symbol(Op::kNot, s)) + canonical_boolean(f[0], s, true);
    default: break;
  }
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < f.size(); ++i) parts.push_back(canonical_boolean(f[i], s, true));
  if (f.kind() != Op::kImplies) std::sort(parts.begin(), parts.end());
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) out += std::string(" ") + symbol(f.kind(), s) + " ";
    out += parts[i];
  }
  if (!nested) return out;
  return s == Syntax::kLatex ? "\\left(" + out + "\\right)" : "(" + out + ")";
}

}  // namespace

std::string binding_to_string(Formula binding, Syntax syntax) {
  return canonical_boolean(binding, syntax, false);
}

bool is_bare_ap_name(const std::string& name) {
  if (name.empty() || is_keyword(name)) return false;
  unsigned char c0 = static_cast<unsigned char>(name[0]);
  if (!(std::isalpha(c0) || c0 == '_')) return false;
  for (unsigned char c : name)
    if (!(std::isalnum(c) || c == '_')) return false;
  // A leading run of F/G/X followed by anything but an uppercase letter (or
  // nothing) lexes as operators.
  std::size_t i = 0;
  while (i < name.size() && (name[i] == 'F' || name[i] == 'G' || name[i] == 'X')) ++i;
  if (i > 0 && (i == name.size() || !std::isupper(static_cast<unsigned char>(name[i]))))
    return false;
  return true;
}

std::string ap_to_string(const Proposition& p, Syntax syntax) {
  if (syntax == Syntax::kSpot && !p.spot_text.empty()) return p.spot_text;
  if (p.is_bound_object()) {
    std::string cls = syntax == Syntax::kLatex ? latex_ap(p.object_class) : p.object_class;
    return cls + "^{" + binding_to_string(p.binding, syntax) + "}";
  }
  if (syntax == Syntax::kLatex) return latex_ap(p.name);
  if (is_bare_ap_name(p.name)) return p.name;
  std::string out = "\"";
  for (char c : p.name) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string to_string(Formula f, Syntax syntax) {
  if (!f) return "<null>";
  std::string out;
  print(out, f, syntax);
  return out;
}

}  // namespace vrpc::ltl
