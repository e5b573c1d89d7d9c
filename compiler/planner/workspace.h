// What TL-RRT* needs of the world, as an interface (OMPL's separation of
// state space, validity checking and planning): the planner never opens a
// file and never sees a map format. compiler/world provides the real one;
// tests provide small ones.
#pragma once

#include <optional>
#include <random>
#include <vector>

#include "compiler/automata/word.h"
#include "compiler/ltl/formula.h"
#include "compiler/world/geometry.h"

namespace vrpc::planner {

/// Points, boxes, distance and lerp are the world's (compiler/world/geometry.h).
using world::Point;
using Box = world::Box2;
using world::distance;
using world::lerp;

/// A maximal piece [t0, t1] of a segment on which the label is constant
/// (evaluated inside the piece; boundary points may differ).
struct LabelPiece {
  double t0 = 0;               ///< start parameter in [0, 1]
  double t1 = 1;               ///< end parameter in [0, 1]
  automata::Letter label = 0;  ///< the label on the open piece
};

/// The workspace of one robot: free space with its footprint, and the
/// labeling function L over a fixed list of propositions.
class Workspace {
 public:
  virtual ~Workspace() = default;

  /// The propositions that labels refer to (bit i = props()[i]).
  virtual const std::vector<ltl::Formula>& props() const = 0;
  /// Bounds of the sampling domain.
  virtual Box bounds() const = 0;
  /// The footprint placed at p is collision-free and inside the bounds.
  virtual bool valid(Point p) const = 0;
  /// The footprint swept along a→b is collision-free.
  virtual bool valid(Point a, Point b) const = 0;
  /// L(p): the propositions that hold at p.
  virtual automata::Letter label(Point p) const = 0;
  /// The maximal constant-label pieces of a→b, in order, covering [0, 1].
  virtual std::vector<LabelPiece> pieces(Point a, Point b) const = 0;
  /// A random point where proposition `prop` holds (inside its region, or
  /// within the interaction radius of an instance), or nullopt when it holds
  /// nowhere on this map.
  virtual std::optional<Point> sample_where(std::size_t prop, std::mt19937_64& rng) const = 0;
};

/// A letter of a path's word and where it is first read.
struct WordLetter {
  automata::Letter label = 0;  ///< the letter
  Point at;                   ///< where its piece begins (b itself for the final letter)
};

/// The letters read when moving along a→b after L(a) has been read: the
/// labels of the segment's pieces in order (the first piece skipped when it
/// equals L(a), the last when it equals L(b)), then L(b). This is the one
/// definition of a path's word; the verifier recomputes it independently.
std::vector<WordLetter> segment_word(const Workspace& ws, Point a, Point b);

/// segment_word without the positions.
std::vector<automata::Letter> segment_letters(const Workspace& ws, Point a, Point b);

}  // namespace vrpc::planner
