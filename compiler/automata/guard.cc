#include "compiler/automata/guard.h"

#include <stdexcept>
#include <unordered_map>

#include "compiler/automata/bdd_dict.h"
#include "compiler/ltl/print.h"

namespace vrpc::automata {

CubeGuard cube_guard(const bdd& guard, const std::vector<ltl::Formula>& aps) {
  if (aps.size() > 64) throw std::invalid_argument("cube_guard: more than 64 propositions");
  std::unordered_map<ltl::Formula, int> index;
  for (std::size_t i = 0; i < aps.size(); ++i) index.emplace(aps[i], static_cast<int>(i));
  CubeGuard out;
  ltl::Formula sop = boolean_of_bdd(guard);
  if (sop.is_ff()) return out;
  auto lit_into = [&](ltl::Formula lit, Cube& c) {
    bool neg = lit.kind() == ltl::Op::kNot;
    ltl::Formula ap = neg ? lit[0] : lit;
    auto it = index.find(ap);
    if (it == index.end())
      throw std::invalid_argument("cube_guard: proposition '" + ap.ap_name() +
                                  "' is not in the automaton's list");
    (neg ? c.neg : c.pos) |= Letter{1} << it->second;
  };
  auto cube_of = [&](ltl::Formula term) {
    Cube c;
    if (term.is_tt()) return c;
    if (term.kind() == ltl::Op::kAnd)
      for (ltl::Formula l : term.children()) lit_into(l, c);
    else
      lit_into(term, c);
    return c;
  };
  if (sop.kind() == ltl::Op::kOr)
    for (ltl::Formula t : sop.children()) out.cubes.push_back(cube_of(t));
  else
    out.cubes.push_back(cube_of(sop));
  return out;
}

}  // namespace vrpc::automata
