#include "compiler/automata/map_language.h"

#include <algorithm>

#include "compiler/automata/bdd_dict.h"

namespace vrpc::automata {

namespace {

/// The full cube of letter `l` over `props`.
bdd cube_of(Letter l, const std::vector<ltl::Formula>& props) {
  bdd c = bddtrue;
  for (std::size_t i = 0; i < props.size(); ++i)
    c &= ((l >> i) & 1) ? bdd_of_ap(props[i]) : !bdd_of_ap(props[i]);
  return c;
}

}  // namespace

Nba restrict_to_letters(const Nba& nba, const std::vector<ltl::Formula>& props,
                        const std::vector<Letter>& letters) {
  ensure_bdd_init();
  bdd possible = bddfalse;
  for (Letter l : letters) possible |= cube_of(l, props);
  Nba r = nba;
  r.aps = props;
  for (auto& es : r.out) {
    for (auto& e : es) e.guard &= possible;
    es.erase(std::remove_if(es.begin(), es.end(),
                            [](const NbaEdge& e) { return e.guard == bddfalse; }),
             es.end());
  }
  return r;
}

MapSatisfiability satisfiable_over(const Nba& nba, const std::vector<ltl::Formula>& props,
                                   const std::vector<Letter>& letters, Letter start) {
  MapSatisfiability out;
  Nba r = restrict_to_letters(nba, props, letters);
  if (r.num_states() == 0 || is_empty(r)) {
    out.verdict = MapVerdict::kNoWord;
    return out;
  }
  // A fresh initial state that reads only the start letter, then goes on as
  // the old initial state would.
  const bdd first = cube_of(start, props);
  const StateId q0 = r.initial;
  const StateId s = r.add_state(false);
  for (const NbaEdge& e : std::vector<NbaEdge>(r.out[q0])) {
    bdd g = e.guard & first;
    if (g == bddfalse) continue;
    r.add_edge(s, e.dst, g);
    out.after_start.push_back(e.dst);
  }
  r.initial = s;
  if (out.after_start.empty()) {
    out.verdict = MapVerdict::kStartRefused;
    return out;
  }
  out.example = find_accepting_run(r);
  out.verdict = out.example ? MapVerdict::kSatisfiable : MapVerdict::kStartDeadEnd;
  return out;
}

std::string why_not(const MapSatisfiability& s, const std::vector<ltl::Formula>& props, Letter start) {
  const std::string l = letter_set_string(start, props);
  switch (s.verdict) {
    case MapVerdict::kSatisfiable: return "";
    case MapVerdict::kNoWord: return "no word made of the letters this map produces satisfies it";
    case MapVerdict::kStartRefused:
      return "the start's label " + l +
             " is refused by the automaton's initial state (the word of every path begins with the "
             "label at the start)";
    case MapVerdict::kStartDeadEnd:
      return "the start's label " + l +
             " leads only to automaton states from which no accepting cycle is reachable over the "
             "letters this map produces";
  }
  return "";
}

}  // namespace vrpc::automata
