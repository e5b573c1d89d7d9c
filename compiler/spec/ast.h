// The syntax tree of a mission file, as written (before lowering).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/common/source.h"

namespace vrpc::spec::ast {

/// Expression kinds: one per LTL operator, whatever its spelling.
enum class ExprKind {
  kTrue,     ///< `true`
  kFalse,    ///< `false`
  kName,     ///< a proposition (region or free name); `name` holds it
  kObject,   ///< `cls^{binding}`: `name` is the class, kids[0] the binding
  kRef,      ///< `$name`, a use of a definition
  kNot,      ///< `! f`
  kX,        ///< `X f`
  kF,        ///< `F f`
  kG,        ///< `G f`
  kAnd,      ///< `f & g & ...` (n-ary, n >= 2)
  kOr,       ///< `f | g | ...` (n-ary, n >= 2)
  kXor,      ///< `f xor g` (left-associative)
  kImplies,  ///< `f -> g` (right-associative)
  kEquiv,    ///< `f <-> g` (right-associative, same level as `->`)
  kU,        ///< `f U g`
  kR,        ///< `f R g` (also spelled `V`)
  kW,        ///< `f W g`
  kM,        ///< `f M g`
};

/// One expression node. Spans cover the node as written, parentheses included.
struct Expr {
  ExprKind kind = ExprKind::kTrue;          ///< the operator
  Span span;                                ///< the whole expression
  Span op_span;                             ///< the operator token (the name for leaves)
  std::string name;                         ///< kName, kObject (class), kRef (definition name)
  std::vector<std::unique_ptr<Expr>> kids;  ///< operands in source order
  int depth = 1;                            ///< height of the tree under this node
};

/// An owning expression pointer.
using ExprPtr = std::unique_ptr<Expr>;

/// A comment line kept for the formatter.
struct CommentLine {
  std::string text;           ///< as written, starting with `#` or `//`
  bool blank_before = false;  ///< an empty line separates it from what precedes it
};

/// Item kinds of a mission file.
enum class ItemKind {
  kMission,  ///< `mission name`
  kMap,      ///< `map "path"`
  kLet,      ///< `let name = formula`
  kTask,     ///< `task formula`
};

/// One item (one logical line) of a mission file.
struct Item {
  ItemKind kind = ItemKind::kTask;   ///< what it is
  Span span;                         ///< keyword to end of item
  Span keyword_span;                 ///< the keyword
  std::string name;                  ///< mission name, map path, or definition name
  Span name_span;                    ///< where `name` is written
  ExprPtr formula;                   ///< kLet / kTask; null when it failed to parse
  std::uint32_t first_line = 1;      ///< line of the keyword
  std::uint32_t last_line = 1;       ///< line of the last token
  std::vector<CommentLine> leading;  ///< comments before it (and inside it)
  std::string trailing;              ///< comment after it on its last line, or ""
  bool blank_before = false;         ///< an empty line precedes it (or its comments)
};

/// How operators are spelled by the formatter.
enum class Notation {
  kAscii,    ///< Spot's ASCII: `G F a & (b U c)`
  kUnicode,  ///< the paper's: `□◇a ∧ (b 𝒰 c)`
};

/// A whole mission file.
struct File {
  std::vector<Item> items;               ///< in source order
  std::vector<CommentLine> trailing;     ///< comments after the last item
  Notation notation = Notation::kAscii;  ///< Unicode when any operator was spelled in Unicode
};

}  // namespace vrpc::spec::ast
