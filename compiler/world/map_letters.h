// The letters a map can produce: which labels L(x) (over a task's
// propositions, exploration included) the robot can read on its map, from
// its start. `vrpc lint` and `vrpc check` restrict the task's automaton to
// these letters (automata/map_language.h); this is the one place they are
// computed.
#pragma once

#include <vector>

#include "compiler/world/task_labeling.h"

namespace vrpc::world {

/// The letters of a map over a labeling's propositions.
struct MapLetters {
  Label start = 0;             ///< L(start): the first letter of every word the robot reads
  std::vector<Label> letters;  ///< the distinct letters, sorted; `start` is one of them
  double grid = 0.1;           ///< the scan's spacing, metres
};

/// Scans the free space reachable from the start: a flood fill over the
/// centres of a `grid`-metre grid (4-connected; a centre is free when the
/// footprint placed there is collision-free, neighbours are taken as
/// connected without a swept check, as world::check_map_connectivity does),
/// seeded from the free centres around the start that the start reaches by
/// a free straight motion. The letters are L(start) and the labels of the
/// reached centres. Approximate: a letter that only holds on a sliver
/// thinner than the grid, or only on a boundary line (a point in two closed
/// regions at once), can be missed; every letter listed occurs.
MapLetters map_letters(const TaskLabeling& lab, double grid = 0.1);

}  // namespace vrpc::world
