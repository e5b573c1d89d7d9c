// Helpers shared by the verify tests: formulas over a, b, c, d and words
// written as strings.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "compiler/automata/word.h"
#include "compiler/ltl/formula.h"

namespace vrpc::verify::testing {

inline ltl::Formula ap(const char* n) {
  return ltl::Formula::ap(n);
}
inline std::vector<ltl::Formula> abcd() {
  return {ap("a"), ap("b"), ap("c"), ap("d")};
}

/// A word over a, b, c, d: letters separated by spaces, `|` between prefix
/// and cycle, a letter lists its true propositions (`-` for none):
/// `"a ab | - b"` is {a}{a,b}({}{b})^ω.
inline automata::LassoWord word(const std::string& s) {
  automata::LassoWord w;
  w.aps = abcd();
  std::istringstream in(s);
  std::string tok;
  bool cycle = false;
  while (in >> tok) {
    if (tok == "|") {
      cycle = true;
      continue;
    }
    automata::Letter l = 0;
    for (char c : tok)
      if (c >= 'a' && c <= 'd') l |= automata::Letter{1} << (c - 'a');
    (cycle ? w.cycle : w.prefix).push_back(l);
  }
  if (!cycle) {  // no bar: everything is the cycle
    w.cycle = w.prefix;
    w.prefix.clear();
  }
  return w;
}

}  // namespace vrpc::verify::testing
