// Printers for formulas: Spot's ASCII syntax, the paper's Unicode, LaTeX.
#pragma once

#include <string>

#include "compiler/ltl/formula.h"

namespace vrpc::ltl {

/// Output notation.
enum class Syntax {
  kSpot,     ///< `G F a & (b U c)`: re-parses with Spot and with vrpc
  kUnicode,  ///< `□◇a ∧ (b 𝒰 c)`, as the paper writes
  kLatex,    ///< `\square \lozenge a \land (b \mathbin{\mathcal{U}} c)`
};

/// Prints `f` in the chosen notation. As Spot does, every operand that is
/// itself a binary operator is parenthesized (`(a & b) | c`, `a U (b U c)`),
/// unary operators take no parentheses (`GFa`, `G!a`), so the text reads the
/// same under any precedence convention; it re-parses to the same formula.
std::string to_string(Formula f, Syntax syntax = Syntax::kSpot);

/// Prints an atomic proposition's name, quoted ("...") when it would not
/// re-lex as itself (a keyword, `Fa`, a name with spaces).
std::string ap_to_string(const Proposition& p, Syntax syntax = Syntax::kSpot);

/// A Boolean binding in canonical form: commutative operands sorted by their
/// text (`B | C` however the formula was built), binary operands of binary
/// operators parenthesized. Used for the names of bound propositions.
std::string binding_to_string(Formula binding, Syntax syntax = Syntax::kSpot);

/// True if `name` is printed bare in Spot syntax (no quotes needed).
bool is_bare_ap_name(const std::string& name);

}  // namespace vrpc::ltl
