// The automaton as the planner uses it: guards as cubes over the workspace's
// propositions, letter-by-letter successor sets, and the NBA distances that
// bias TL-RRT*'s sampling.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "compiler/automata/guard.h"
#include "compiler/automata/nba.h"
#include "compiler/planner/workspace.h"

namespace vrpc::planner {

/// "Unreachable" in NBA distances.
inline constexpr int kUnreachable = std::numeric_limits<int>::max();

/// An Nba re-expressed over a Workspace's propositions.
class NbaView {
 public:
  /// One outgoing edge with its guard as cubes.
  struct Edge {
    automata::StateId dst;     ///< destination
    automata::CubeGuard guard; ///< over ws.props()
    bool possible;             ///< some cube's positive propositions can each hold on the map (sound)
    bool likely;               ///< a point satisfying some cube was found by sampling
  };

  /// Builds the view; every proposition of `nba` must be in ws.props().
  NbaView(const automata::Nba& nba, const Workspace& ws);

  std::size_t num_states() const { return edges_.size(); }
  automata::StateId initial() const { return initial_; }
  bool accepting(automata::StateId q) const { return accepting_[q]; }
  const std::vector<Edge>& out(automata::StateId q) const { return edges_[q]; }

  /// States reached from q by reading `letters` in order (sorted, unique).
  std::vector<automata::StateId> advance(automata::StateId q,
                                         const std::vector<automata::Letter>& letters) const;

  /// Accepting states that lie on a cycle of possible edges (a suffix can
  /// only close through those).
  const std::vector<automata::StateId>& recurrent_accepting() const { return recurrent_; }
  /// Distance in possible edges from q to the nearest recurrent accepting
  /// state (kUnreachable proves that no plan exists from q).
  int distance_to_acceptance(automata::StateId q) const { return to_acc_[q]; }
  /// The same over likely edges where that reaches acceptance (a sharper
  /// sampling bias), else the possible-edge distance.
  int bias_to_acceptance(automata::StateId q) const { return bias_acc_[q]; }
  /// Distances from every state to `target` over likely edges, falling back
  /// to possible edges per state (kUnreachable if none).
  std::vector<int> distances_to(automata::StateId target) const;

 private:
  automata::StateId initial_ = 0;
  std::vector<bool> accepting_;
  std::vector<std::vector<Edge>> edges_;
  std::vector<automata::StateId> recurrent_;
  std::vector<int> to_acc_;
  std::vector<int> bias_acc_;

  std::vector<int> bfs(const std::vector<automata::StateId>& targets, bool likely_only) const;
};

}  // namespace vrpc::planner
