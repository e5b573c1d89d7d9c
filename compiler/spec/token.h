// Tokens of the mission language (grammar/mission.ebnf).
#pragma once

#include <cstdint>
#include <string>

#include "compiler/common/source.h"

namespace vrpc::spec {

/// Token kinds. Every spelling of an operator (Spot, LTL2BA/Promela,
/// Unicode) maps to one kind; Token::text keeps the spelling as written.
enum class Tok : std::uint8_t {
  kEof,      ///< end of the text
  kNewline,  ///< end of a line (mission files only; formulas end there)
  kError,    ///< a lexical error, already reported
  kWord,     ///< a name: proposition, object class, region, definition or mission name
  kString,   ///< a double-quoted name; Token::value holds it unescaped
  kRef,      ///< `$name`, a reference to a definition; Token::value holds the name
  kNumber,   ///< a number other than 0 and 1 (only ever an error)
  kTrue,     ///< `true`, `1`, `⊤`
  kFalse,    ///< `false`, `0`, `⊥`
  kNot,      ///< `!`, `~`, `¬`
  kX,        ///< `X`, `○`, `◯`
  kF,        ///< `F`, `<>`, `◇`, `◊`
  kG,        ///< `G`, `[]`, `□`
  kAnd,      ///< `&`, `&&`, `/\`, `∧`
  kOr,       ///< `|`, `||`, `\/`, `∨`
  kXor,      ///< `xor`, `⊕`
  kImplies,  ///< `->`, `-->`, `=>`, `→`, `⟶`, `⇒`
  kEquiv,    ///< `<->`, `<-->`, `<=>`, `↔`, `⟷`, `⇔`
  kU,        ///< `U`, `𝒰`
  kR,        ///< `R`, `V`, `ℛ`
  kW,        ///< `W`, `𝒲`
  kM,        ///< `M`, `ℳ`
  kLParen,   ///< `(`
  kRParen,   ///< `)`
  kLBrace,   ///< `{`
  kRBrace,   ///< `}`
  kCaret,    ///< `^`, the binding superscript
  kEquals,   ///< `=` (in `let name = ...`)
  kMission,  ///< keyword `mission` (mission files only)
  kMap,      ///< keyword `map` (mission files only)
  kLet,      ///< keyword `let` (mission files only)
  kTask,     ///< keyword `task` (mission files only)
};

/// One token with its place in the source.
struct Token {
  Tok kind = Tok::kEof;        ///< what it is
  Span span;                   ///< where it is
  std::string text;            ///< the spelling as written (for messages)
  std::string value;           ///< decoded name for kWord / kString / kRef
  std::uint32_t line = 1;      ///< 1-based line of span.begin
  bool first_on_line = false;  ///< no other token before it on its line
  bool at_column_1 = false;    ///< starts at the very beginning of its line
  bool unicode = false;        ///< spelled with a Unicode operator symbol
};

/// True for the item keywords `mission`, `map`, `let`, `task`.
inline bool is_item_keyword(Tok t) {
  return t == Tok::kMission || t == Tok::kMap || t == Tok::kLet || t == Tok::kTask;
}

}  // namespace vrpc::spec
