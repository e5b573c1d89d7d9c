#include "compiler/automata/dot.h"

#include "compiler/automata/bdd_dict.h"

namespace vrpc::automata {

std::string dot_quote(std::string_view s, std::string_view newline) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\', out += c;
    else if (c == '\n')
      out += newline;
    else
      out += c;
  }
  return out + "\"";
}

std::string to_dot(const Nba& nba, std::string_view name) {
  std::string out = "digraph \"nba\" {\n  rankdir=LR;\n";
  if (!name.empty()) out += "  label=" + dot_quote(name) + ";\n  labelloc=\"t\";\n";
  out += "  node [shape=circle];\n";
  if (nba.num_states() > 0)
    out += "  I [label=\"\", style=invis, width=0];\n  I -> " + std::to_string(nba.initial) + ";\n";
  for (StateId q = 0; q < nba.num_states(); ++q) {
    out += "  " + std::to_string(q) + " [label=\"" + std::to_string(q) + "\"";
    if (nba.accepting[q]) out += ", shape=doublecircle";
    if (q < nba.names.size() && !nba.names[q].empty())
      out += ", tooltip=" + dot_quote(nba.names[q]);
    out += "];\n";
  }
  for (StateId q = 0; q < nba.num_states(); ++q)
    for (const NbaEdge& e : nba.out[q])
      out += "  " + std::to_string(q) + " -> " + std::to_string(e.dst) +
             " [label=" + dot_quote(bdd_to_string(e.guard)) + "];\n";
  out += "}\n";
  return out;
}

}  // namespace vrpc::automata
