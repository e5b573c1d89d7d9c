#include "compiler/automata/satisfiability.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/translate.h"

namespace vrpc::automata {

namespace {

bool satisfiable(const std::vector<ltl::Formula>& fs) { return !is_empty(translate(ltl::Formula::And(fs))); }

std::vector<ltl::Formula> pick(const std::vector<ltl::Formula>& all,
                               const std::vector<std::size_t>& idx) {
  std::vector<ltl::Formula> out;
  for (std::size_t i : idx) out.push_back(all[i]);
  return out;
}

/// Smallest unsatisfiable subset by increasing size (n small), else deletion.
std::vector<std::size_t> unsat_core(const std::vector<ltl::Formula>& cs, std::size_t exact_limit,
                                    bool& minimum) {
  const std::size_t n = cs.size();
  if (n <= exact_limit) {
    minimum = true;
    for (std::size_t k = 1; k <= n; ++k) {
      // Enumerate k-subsets in lexicographic order.
      std::vector<std::size_t> idx(k);
      for (std::size_t i = 0; i < k; ++i) idx[i] = i;
      while (true) {
        if (!satisfiable(pick(cs, idx))) return idx;
        std::size_t i = k;
        while (i > 0 && idx[i - 1] == n - k + i - 1) --i;
        if (i == 0) break;
        ++idx[i - 1];
        for (std::size_t j = i; j < k; ++j) idx[j] = idx[j - 1] + 1;
      }
    }
  }
  minimum = false;
  std::vector<std::size_t> core(n);
  for (std::size_t i = 0; i < n; ++i) core[i] = i;
  for (std::size_t i = 0; i < core.size();) {
    std::vector<std::size_t> without = core;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    if (!without.empty() && !satisfiable(pick(cs, without)))
      core = std::move(without);
    else
      ++i;
  }
  return core;
}

}  // namespace

SatReport analyze_satisfiability(const std::vector<ltl::Formula>& conjuncts,
                                 const SatOptions& opts) {
  if (conjuncts.empty()) throw std::invalid_argument("analyze_satisfiability: no conjunct");
  SatReport r;
  r.task = ltl::Formula::And(conjuncts);
  ensure_bdd_init();  // not part of the translation time
  auto t0 = std::chrono::steady_clock::now();
  r.nba = translate(r.task);
  r.translate_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.example = find_accepting_run(r.nba);
  if (!r.example) {
    r.core = unsat_core(conjuncts, opts.exact_core_limit, r.core_is_minimum);
    return r;
  }
  if (!opts.vacuity) return r;
  r.valid = is_empty(translate(ltl::Formula::Not(r.task)));
  if (r.valid || conjuncts.size() < 2) return r;
  for (std::size_t i = 0; i < conjuncts.size(); ++i) {
    std::optional<std::size_t> earlier;
    for (std::size_t j = 0; j < i; ++j)
      if (conjuncts[j] == conjuncts[i]) earlier = j;
    bool implied = earlier.has_value();
    if (!implied) {
      // Implied by the others, not counting later copies of itself.
      std::vector<ltl::Formula> rest;
      for (std::size_t j = 0; j < conjuncts.size(); ++j)
        if (conjuncts[j] != conjuncts[i]) rest.push_back(conjuncts[j]);
      if (rest.empty()) continue;
      rest.push_back(ltl::Formula::Not(conjuncts[i]));
      implied = !satisfiable(rest);
    }
    if (implied) {
      r.implied.push_back(i);
      r.repeats.push_back(earlier);
    }
  }
  return r;
}

}  // namespace vrpc::automata
