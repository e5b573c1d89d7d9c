#include "verify/random_word.h"

#include <stdexcept>
#include <string>

#include "compiler/ltl/random_formula.h"

namespace vrpc::verify {

automata::LassoWord random_word(std::mt19937_64& rng, const std::vector<ltl::Formula>& aps,
                                const RandomWordOptions& o) {
  if (o.min_cycle < 1 || o.max_cycle < o.min_cycle || o.max_prefix < o.min_prefix)
    throw std::invalid_argument(
        "random_word: need min_prefix <= max_prefix and 1 <= min_cycle <= max_cycle, got "
        "prefix [" +
        std::to_string(o.min_prefix) + ", " + std::to_string(o.max_prefix) + "], cycle [" +
        std::to_string(o.min_cycle) + ", " + std::to_string(o.max_cycle) + "]");
  if (aps.size() > 64)
    throw std::invalid_argument("random_word: at most 64 propositions, got " +
                                std::to_string(aps.size()));
  const automata::Letter mask =
      aps.size() == 64 ? ~automata::Letter{0} : (automata::Letter{1} << aps.size()) - 1;
  automata::LassoWord w;
  w.aps = aps;
  std::size_t np = ltl::uniform_index(rng, o.min_prefix, o.max_prefix);
  std::size_t nc = ltl::uniform_index(rng, o.min_cycle, o.max_cycle);
  for (std::size_t i = 0; i < np; ++i) w.prefix.push_back(rng() & mask);
  for (std::size_t i = 0; i < nc; ++i) w.cycle.push_back(rng() & mask);
  return w;
}

}  // namespace vrpc::verify
