// Reading and writing automata in the Hanoi Omega-Automata format, HOA v1
// (Babiak et al., CAV 2015; https://adl.github.io/hoaf/), as Spot,
// ltl2tgba and autfilt print it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "compiler/automata/nba.h"
#include "compiler/common/diagnostic.h"
#include "compiler/common/source.h"

namespace vrpc::automata {

/// Prints `nba` as HOA v1: `HOA: v1`, `name:` (when `name` is not empty),
/// `States:`, `Start:`, `AP:`, `acc-name: Buchi`, `Acceptance: 1 Inf(0)`,
/// `properties: trans-labels explicit-labels state-acc`, then one `State:`
/// per state (with its name as a quoted comment when `nba.names` has one,
/// and `{0}` when accepting) followed by its edges `[guard] dst`. Guards are
/// printed over AP indices as an irredundant sum of products (`0&!1 | 2`,
/// `t`), literals in AP order, so the output is deterministic. A guard on a
/// proposition missing from `nba.aps` throws std::invalid_argument.
std::string to_hoa(const Nba& nba, std::string_view name = "");

/// The result of parse_hoa: an automaton when there is no error.
struct HoaParse {
  std::optional<Nba> nba;  ///< the automaton (state-based Büchi), absent on error
  Diagnostics diags;       ///< located errors (and nothing else so far)
};

/// Reads one HOA v1 automaton. Supported: explicit labels (`t`, `f`, AP
/// indices, `!`, `&`, `|`, parentheses, `@alias` from `Alias:` headers) on
/// edges or on states; `Acceptance: 1 Inf(0)` (more generally `n Inf(k)`)
/// with marks on states (kept state-based) or on transitions (made
/// state-based by a two-copy construction: copy 1 of a state is entered by
/// the accepting transitions and is the accepting copy), `Acceptance: 0 t`
/// (every state accepting) and `0 f` (none); several `Start:` lines (a fresh
/// initial state with the union of their outgoing edges). APs are mapped to
/// `ltl::Formula::ap(name)`, except that a name equal to the canonical name
/// of a bound object proposition created earlier in the process
/// (`doctor^{room_b | room_c}`) maps to that proposition. Anything else —
/// generalized Büchi, co-Büchi, Rabin, parity, alternation (`&` in `Start:`
/// or in a destination), implicit labels — is a located error saying what
/// is supported. Unknown headers (`tool:`, `properties:`, ...) are skipped,
/// and so is anything after the first `--END--`.
HoaParse parse_hoa(std::shared_ptr<const SourceFile> file);

}  // namespace vrpc::automata
