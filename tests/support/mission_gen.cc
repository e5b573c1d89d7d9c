#include "tests/support/mission_gen.h"

#include <numeric>
#include <stdexcept>

#include "compiler/ltl/random_formula.h"
#include "compiler/spec/parse.h"

namespace vrpc::testing {

const char* to_string(MissionPattern p) {
  switch (p) {
    case MissionPattern::kSafety: return "safety";
    case MissionPattern::kSafetyPair: return "safety-pair";
    case MissionPattern::kUntil: return "until";
    case MissionPattern::kSequence: return "sequence";
    case MissionPattern::kResponse: return "response";
    case MissionPattern::kRecurrence: return "recurrence";
    case MissionPattern::kReach: return "reach";
    case MissionPattern::kDisjunction: return "disjunction";
  }
  return "?";
}

namespace {

struct Drawer {
  std::mt19937_64& rng;
  const world::MapNames& names;
  const MissionGenOptions& o;

  std::size_t pick(std::size_t n) { return ltl::uniform_index(rng, 0, n - 1); }
  bool chance(unsigned per_mille) { return ltl::uniform_index(rng, 0, 999) < per_mille; }
  const std::string& region() { return names.regions[pick(names.regions.size())]; }
  /// Two distinct regions when the map has them.
  std::pair<std::string, std::string> two_regions() {
    std::string r = region(), s = region();
    for (int k = 0; k < 8 && s == r && names.regions.size() > 1; ++k) s = region();
    return {r, s};
  }
  /// A target: a region, an object class, or a bound class.
  std::string target() {
    if (names.classes.empty() || !chance(o.object_per_mille)) return region();
    std::string cls = names.classes[pick(names.classes.size())].name;
    if (!chance(o.binding_per_mille)) return cls;
    if (chance(500)) {
      auto [r, s] = two_regions();
      return cls + "^{" + r + (r == s ? "" : " | " + s) + "}";
    }
    return cls + "^{!" + region() + "}";
  }
  MissionPattern pattern() {
    unsigned total = std::accumulate(o.weights.begin(), o.weights.end(), 0u);
    std::size_t k = ltl::uniform_index(rng, 0, total - 1);
    for (std::size_t i = 0; i < kMissionPatterns; ++i) {
      if (k < o.weights[i]) return static_cast<MissionPattern>(i);
      k -= o.weights[i];
    }
    return MissionPattern::kReach;
  }
  std::string part(MissionPattern p) {
    switch (p) {
      case MissionPattern::kSafety: return "G !" + region();
      case MissionPattern::kSafetyPair: {
        auto [r, s] = two_regions();
        return r == s ? "G !" + r : "G !(" + r + " & " + s + ")";
      }
      case MissionPattern::kUntil: return "!" + region() + " U " + target();
      case MissionPattern::kSequence: return "F (" + target() + " & X F " + target() + ")";
      case MissionPattern::kResponse: return "G (" + target() + " -> F " + target() + ")";
      case MissionPattern::kRecurrence: return "G F " + target();
      case MissionPattern::kReach: return "F " + target();
      case MissionPattern::kDisjunction: return "F (" + target() + " | " + target() + ")";
    }
    return "1";
  }
};

}  // namespace

GeneratedMission random_mission(std::mt19937_64& rng, const world::MapNames& names,
                                const std::string& map_path, const MissionGenOptions& opts) {
  if (names.regions.empty()) throw std::invalid_argument("random_mission: the map has no region");
  if (std::accumulate(opts.weights.begin(), opts.weights.end(), 0u) == 0)
    throw std::invalid_argument("random_mission: every pattern weight is 0");
  if (opts.min_parts < 1 || opts.max_parts < opts.min_parts)
    throw std::invalid_argument("random_mission: needs 1 <= min_parts <= max_parts");
  Drawer d{rng, names, opts};
  GeneratedMission m;
  std::size_t n = ltl::uniform_index(rng, opts.min_parts, opts.max_parts);
  for (std::size_t i = 0; i < n; ++i) {
    m.patterns.push_back(d.pattern());
    m.parts.push_back(d.part(m.patterns.back()));
  }
  for (std::size_t i = 0; i < n; ++i)
    m.task += (i ? " & " : "") + (n > 1 ? "(" + m.parts[i] + ")" : m.parts[i]);
  spec::FormulaParse p = spec::parse_formula(m.task);
  if (!p.formula) throw std::logic_error("random_mission: generated '" + m.task + "', which does not parse");
  m.formula = p.formula;
  m.text = "mission random\nmap \"" + map_path + "\"\ntask " + m.task + "\n";
  return m;
}

}  // namespace vrpc::testing
