// The canonical formatter of the mission language.
//
// Canonical form: one item per line, in the order `mission`, `map`, the
// definitions (in source order), `task`; comments kept (a comment inside a
// multi-line formula moves above its item; runs of blank lines collapse to
// one); operators spelled in Unicode (`□ ◇ ○ ¬ ∧ ∨ ⊕ → ↔ 𝒰 ℛ 𝒲 ℳ ⊤ ⊥`) when
// the file spelled any operator in Unicode, else in Spot's ASCII
// (`G F X ! & | xor -> <-> U R W M true false`); conjuncts and disjuncts in
// the user's order; the fewest parentheses that keep Spot's precedence,
// except that a `-> <->` or `U R W M` operand of the same level is always
// parenthesized (as Spot prints); bindings written `cls^{...}` with no
// spaces around symbolic operators (`doctor^{B∨C}`).
#pragma once

#include <string>

#include "compiler/spec/ast.h"

namespace vrpc::spec {

/// Canonical text of one formula tree in `notation`. Names that would not
/// re-lex as themselves (keywords, `Fa`, spaces) are quoted.
std::string format_expr(const ast::Expr& e, ast::Notation notation);

/// Canonical text of a mission file tree (one that parsed without errors).
std::string format_file(const ast::File& file);

}  // namespace vrpc::spec
