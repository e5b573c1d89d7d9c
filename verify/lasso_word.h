// The word of a bundle's lasso, recomputed from the map alone (the
// definition in docs/BUNDLE.md), with where each letter is read, for
// counterexamples. Independent of the planner that produced the lasso.
#pragma once

#include <string>
#include <vector>

#include "compiler/automata/word.h"
#include "compiler/bundle/bundle.h"
#include "compiler/world/task_labeling.h"

namespace vrpc::verify {

/// Where a letter of the lasso word is read.
struct LetterSite {
  bool suffix = false;     ///< in the cycle
  std::size_t segment = 0; ///< segment index within its part (the closing one is the last of the suffix)
  world::Point at;         ///< where its piece begins (the segment's end for the final letter)
};

/// The word u·v^ω of the lasso over `lab.props()`, and a site per letter
/// (sites of u, then of v).
struct SitedWord {
  automata::LassoWord word;       ///< the word
  std::vector<LetterSite> sites;  ///< |u| + |v| sites
};

/// Recomputes the word: L(x0), then per segment the labels of its pieces
/// (the first skipped when equal to the label at its start, the last when
/// equal to the label at its end) and the label at its end; the suffix closes
/// back to suffix[0]. Labels are the task labeling's (exploration
/// included), the planner's own definition of L.
SitedWord lasso_word(const bundle::Lasso& lasso, const world::TaskLabeling& lab);

}  // namespace vrpc::verify
