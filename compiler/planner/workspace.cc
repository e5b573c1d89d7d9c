#include "compiler/planner/workspace.h"

namespace vrpc::planner {

std::vector<automata::Letter> segment_letters(const Workspace& ws, Point2 a, Point2 b) {
  std::vector<automata::Letter> out;
  const automata::Letter la = ws.label(a), lb = ws.label(b);
  if (distance(a, b) > 0) {
    std::vector<LabelPiece> ps = ws.pieces(a, b);
    for (std::size_t j = 0; j < ps.size(); ++j) {
      if (j == 0 && ps[j].label == la) continue;
      if (j + 1 == ps.size() && ps[j].label == lb) continue;
      out.push_back(ps[j].label);
    }
  }
  out.push_back(lb);
  return out;
}

}  // namespace vrpc::planner
