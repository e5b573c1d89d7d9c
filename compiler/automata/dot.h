// Graphviz output of automata, for `dot -Tsvg`.
#pragma once

#include <string>
#include <string_view>

#include "compiler/automata/nba.h"

namespace vrpc::automata {

/// A graphviz digraph of `nba` (graph label = `name` when not empty): one
/// circle per state labelled with its number (doublecircle when accepting,
/// tooltip = the state's name when `nba.names` has one), an invisible start
/// node with an arrow to the initial state, and one edge per (src, dst) pair
/// labelled with its guard in Spot syntax (`a & !b`, `1`). All strings are
/// escaped for DOT's double-quoted strings.
std::string to_dot(const Nba& nba, std::string_view name = "");

/// `s` as a DOT double-quoted string: quotes and backslashes escaped, each
/// newline written as `newline` (`\n` centred, `\l` left-justified).
std::string dot_quote(std::string_view s, std::string_view newline = "\\n");

}  // namespace vrpc::automata
