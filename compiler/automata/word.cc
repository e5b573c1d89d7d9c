#include "compiler/automata/word.h"

#include "compiler/ltl/print.h"

namespace vrpc::automata {

namespace {

/// A letter as a full cube over `aps` (`1` when there are no propositions).
std::string letter_to_string(const std::vector<ltl::Formula>& aps, Letter l) {
  if (aps.empty()) return "1";
  std::string out;
  for (std::size_t i = 0; i < aps.size(); ++i) {
    if (i) out += " & ";
    if (!((l >> i) & 1U)) out += '!';
    out += ltl::ap_to_string(aps[i].prop());
  }
  return out;
}

}  // namespace

std::string to_string(const LassoWord& w) {
  std::string out;
  for (Letter l : w.prefix) {
    out += letter_to_string(w.aps, l);
    out += "; ";
  }
  out += "cycle{";
  for (std::size_t i = 0; i < w.cycle.size(); ++i) {
    if (i) out += "; ";
    out += letter_to_string(w.aps, w.cycle[i]);
  }
  out += "}";
  return out;
}

std::string letter_set_string(Letter l, const std::vector<ltl::Formula>& aps) {
  std::string out;
  for (std::size_t i = 0; i < aps.size(); ++i)
    if ((l >> i) & 1U) out += (out.empty() ? "" : ", ") + ltl::ap_to_string(aps[i].prop());
  return "{" + out + "}";
}

}  // namespace vrpc::automata
