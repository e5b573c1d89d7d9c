// What TL-RRT* needs of the world, as an interface (OMPL's separation of
// state space, validity checking and planning): the planner never opens a
// file and never sees a map format. compiler/world provides the real one;
// tests provide small ones.
#pragma once

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "compiler/automata/word.h"
#include "compiler/ltl/formula.h"

namespace vrpc::planner {

/// A point of the plane, in metres.
struct Point2 {
  double x = 0;  ///< metres
  double y = 0;  ///< metres
};

/// Euclidean distance.
inline double distance(Point2 a, Point2 b) {
  double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

/// A point at parameter t of the segment a→b.
inline Point2 lerp(Point2 a, Point2 b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

/// An axis-aligned box.
struct Box {
  Point2 lo;  ///< minimum corner
  Point2 hi;  ///< maximum corner
};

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
  virtual bool valid(Point2 p) const = 0;
  /// The footprint swept along a→b is collision-free.
  virtual bool valid(Point2 a, Point2 b) const = 0;
  /// L(p): the propositions that hold at p.
  virtual automata::Letter label(Point2 p) const = 0;
  /// The maximal constant-label pieces of a→b, in order, covering [0, 1].
  virtual std::vector<LabelPiece> pieces(Point2 a, Point2 b) const = 0;
  /// A random point where proposition `prop` holds (inside its region, or
  /// within the interaction radius of an instance), or nullopt when it holds
  /// nowhere on this map.
  virtual std::optional<Point2> sample_where(std::size_t prop, std::mt19937_64& rng) const = 0;
};

/// A letter of a path's word and where it is first read.
struct WordLetter {
  automata::Letter label = 0;  ///< the letter
  Point2 at;                   ///< where its piece begins (b itself for the final letter)
};

/// The letters read when moving along a→b after L(a) has been read: the
/// labels of the segment's pieces in order (the first piece skipped when it
/// equals L(a), the last when it equals L(b)), then L(b). This is the one
/// definition of a path's word; the verifier recomputes it independently.
std::vector<WordLetter> segment_word(const Workspace& ws, Point2 a, Point2 b);

/// segment_word without the positions.
std::vector<automata::Letter> segment_letters(const Workspace& ws, Point2 a, Point2 b);

}  // namespace vrpc::planner
