#include "compiler/automata/text.h"

#include "compiler/automata/bdd_dict.h"
#include "compiler/ltl/print.h"

namespace vrpc::automata {

std::string to_text(const Nba& nba) {
  std::size_t acc = 0;
  for (bool b : nba.accepting) acc += b;
  std::string out = "Nba: " + std::to_string(nba.num_states()) + " states, " +
                    std::to_string(nba.num_edges()) + " edges, " + std::to_string(acc) +
                    " accepting";
  if (nba.num_states() > 0) out += ", initial " + std::to_string(nba.initial);
  out += "\nAPs:";
  if (nba.aps.empty()) out += " (none)";
  for (ltl::Formula ap : nba.aps) out += " " + ltl::ap_to_string(ap.prop());
  out += "\n";
  for (StateId q = 0; q < nba.num_states(); ++q) {
    out += "State " + std::to_string(q);
    if (q < nba.names.size() && !nba.names[q].empty()) out += " \"" + nba.names[q] + "\"";
    if (nba.accepting[q]) out += " (accepting)";
    out += ":\n";
    if (nba.out[q].empty()) out += "  (no edges)\n";
    for (const NbaEdge& e : nba.out[q])
      out += "  -> " + std::to_string(e.dst) + " : " + bdd_to_string(e.guard) + "\n";
  }
  return out;
}

}  // namespace vrpc::automata
