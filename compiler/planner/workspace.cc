#include "compiler/planner/workspace.h"

namespace vrpc::planner {

std::vector<WordLetter> segment_word(const Workspace& ws, Point a, Point b) {
  std::vector<WordLetter> out;
  const automata::Letter la = ws.label(a), lb = ws.label(b);
  if (distance(a, b) > 0) {
    std::vector<LabelPiece> ps = ws.pieces(a, b);
    for (std::size_t j = 0; j < ps.size(); ++j) {
      if (j == 0 && ps[j].label == la) continue;
      if (j + 1 == ps.size() && ps[j].label == lb) continue;
      out.push_back({ps[j].label, lerp(a, b, ps[j].t0)});
    }
  }
  out.push_back({lb, b});
  return out;
}

std::vector<automata::Letter> segment_letters(const Workspace& ws, Point a, Point b) {
  std::vector<automata::Letter> out;
  for (const WordLetter& w : segment_word(ws, a, b)) out.push_back(w.label);
  return out;
}

}  // namespace vrpc::planner
