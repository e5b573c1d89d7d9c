#include "verify/nba_check.h"

#include <algorithm>
#include <random>

#include "compiler/automata/emptiness.h"
#include "compiler/automata/product.h"
#include "compiler/automata/translate.h"
#include "verify/lasso_semantics.h"
#include "verify/random_word.h"
#include "verify/word_acceptance.h"

namespace vrpc::verify {

NbaCheckResult check_nba(const automata::Nba& nba, ltl::Formula f, const NbaCheckOptions& opts) {
  NbaCheckResult r;
  std::vector<ltl::Formula> aps = ltl::atomic_propositions(f);
  for (ltl::Formula p : nba.aps)
    if (std::find(aps.begin(), aps.end(), p) == aps.end()) aps.push_back(p);
  std::mt19937_64 rng(opts.seed);
  RandomWordOptions wo;
  wo.max_prefix = 6;
  wo.max_cycle = 6;
  for (std::size_t k = 0; k < opts.words; ++k) {
    automata::LassoWord w = random_word(rng, aps, wo);
    bool a = accepts(nba, w), h = holds(f, w);
    ++r.words_checked;
    if (a != h) {
      r.agree = false;
      r.word = w;
      r.automaton_accepts = a;
      r.formula_holds = h;
      r.how = "random word " + std::to_string(k);
      return r;
    }
  }
  // Words the automaton accepts that violate f: the product with ¬f.
  automata::Nba neg = automata::translate(ltl::Formula::Not(f));
  if (auto run = automata::find_accepting_run(automata::intersect(nba, neg))) {
    const automata::LassoWord& w = run->word;
    bool a = accepts(nba, w), h = holds(f, w);
    if (a != h) {  // only a disagreement the semantics confirms counts
      r.agree = false;
      r.word = w;
      r.automaton_accepts = a;
      r.formula_holds = h;
      r.how = "product with the automaton of the negation";
    }
  }
  return r;
}

}  // namespace vrpc::verify
