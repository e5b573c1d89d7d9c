// The NBA's runs on the executed word, all at once (the subset
// construction): which states some run can be in after the letters read so
// far, and for each the most accepting visits of any run that ends there.
// The executive follows one run (its committed state); the task is violated
// only when no run is left, not when the committed one dies — then it
// switches to another run of the same word. verify --trace recomputes the
// same sets from the log.
#pragma once

#include <optional>
#include <vector>

#include "runtime/executive/mission_model.h"

namespace vrpc::executive {

/// The runs of the mission's NBA on a word.
class NbaRuns {
 public:
  /// Before any letter: the initial state, no visits.
  explicit NbaRuns(const MissionModel& mission);

  /// Reads letter l. Returns false (and changes nothing) when no run has a
  /// move on l: the word read so far followed by l is rejected.
  bool read(Letter l);
  /// The letter `l` would leave a run: whether read(l) would succeed.
  bool can_read(Letter l) const;

  /// The states some run is in, ascending.
  std::vector<State> states() const;
  /// Whether some run is in q.
  bool contains(State q) const { return visits_[static_cast<std::size_t>(q)] >= 0; }
  /// The most accepting visits of a run ending in q (-1: no run is in q).
  int visits(State q) const { return visits_[static_cast<std::size_t>(q)]; }
  /// Letters read so far.
  long letters() const { return letters_; }
  /// An accepting state some run is in whose self-loop holds on l (staying
  /// with letter l forever is then accepted), the one with the most visits.
  std::optional<State> accepting_hold(Letter l) const;

 private:
  const MissionModel& mission_;
  std::vector<int> visits_;
  long letters_ = 0;
};

}  // namespace vrpc::executive
