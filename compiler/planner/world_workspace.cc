#include "compiler/planner/world_workspace.h"

namespace vrpc::planner {

WorldWorkspace::WorldWorkspace(const world::World& world, std::vector<ltl::Formula> props,
                               bool explore)
    : world_(world), labeling_(world, std::move(props), explore) {}

std::vector<LabelPiece> WorldWorkspace::pieces(Point a, Point b) const {
  std::vector<world::LabelChange> ch = labeling_.label_changes(a, b);
  std::vector<LabelPiece> out;
  out.reserve(ch.size());
  for (std::size_t i = 0; i < ch.size(); ++i)
    out.push_back({ch[i].t, i + 1 < ch.size() ? ch[i + 1].t : 1.0, ch[i].label});
  return out;
}

}  // namespace vrpc::planner
