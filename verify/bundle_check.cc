#include "verify/bundle_check.h"

#include <cmath>
#include <sstream>

#include "compiler/automata/hoa.h"
#include "compiler/bundle/bundle.h"
#include "compiler/common/sha256.h"
#include "compiler/ltl/print.h"
#include "compiler/spec/parse.h"
#include "compiler/world/labeling.h"
#include "compiler/world/map_loader.h"
#include "compiler/world/world.h"
#include "verify/lasso_semantics.h"
#include "verify/lasso_word.h"
#include "verify/word_acceptance.h"

namespace vrpc::verify {

namespace {

std::string xy(world::Point p) {
  std::ostringstream ss;
  ss.precision(3);
  ss << std::fixed << "(" << p.x << ", " << p.y << ")";
  return ss.str();
}

world::Point pt(const bundle::Step& s) { return {s.at.x, s.at.y}; }
world::Point pt(const bundle::XY& s) { return {s.x, s.y}; }

std::string segment_name(bool suffix, std::size_t i, std::size_t n_suffix) {
  if (!suffix) return "prefix segment " + std::to_string(i);
  if (i + 1 == n_suffix) return "the loop-closing segment (suffix " + std::to_string(i) + ")";
  return "suffix segment " + std::to_string(i);
}

/// Where a blocked segment first collides (sampled every 2 cm), or its start.
world::Point first_collision(const world::World& w, world::Point a, world::Point b) {
  double len = world::distance(a, b);
  int n = std::max(1, static_cast<int>(len / 0.02));
  for (int k = 0; k <= n; ++k) {
    world::Point p = world::lerp(a, b, static_cast<double>(k) / n);
    if (!w.is_free(p)) return p;
  }
  return a;
}

/// Literals of a guard written as `a & !b & c` (or `1`).
std::vector<std::pair<ltl::Formula, bool>> literals(ltl::Formula g) {
  std::vector<std::pair<ltl::Formula, bool>> out;
  std::vector<ltl::Formula> parts = g.kind() == ltl::Op::kAnd ? g.children() : std::vector<ltl::Formula>{g};
  for (ltl::Formula l : parts) {
    if (l.kind() == ltl::Op::kAp) out.push_back({l, true});
    else if (l.kind() == ltl::Op::kNot && l[0].kind() == ltl::Op::kAp) out.push_back({l[0], false});
  }
  return out;
}

/// A sentence on why a conjunct fails on the word (the common shapes), or "".
std::string why(ltl::Formula c, const SitedWord& sw) {
  using ltl::Op;
  if (c.kind() == Op::kG && c[0].kind() == Op::kF && c[0][0].kind() == Op::kAp)
    return "'" + ltl::to_string(c[0][0]) + "' never holds on the suffix cycle, which repeats forever";
  if (c.kind() == Op::kF && c[0].kind() == Op::kAp)
    return "'" + ltl::to_string(c[0]) + "' never holds along the lasso";
  if (c.kind() == Op::kG && c[0].is_boolean()) {
    std::vector<bool> at = holds_at(c[0], sw.word);
    for (std::size_t i = 0; i < at.size(); ++i)
      if (!at[i])
        return "'" + ltl::to_string(c[0]) + "' fails at " + xy(sw.sites[i].at) + " (" +
               (sw.sites[i].suffix ? "suffix" : "prefix") + " segment " +
               std::to_string(sw.sites[i].segment) + ")";
  }
  return "";
}

}  // namespace

BundleCheck verify_bundle_file(const std::string& bundle_path, const std::string& spec_path,
                               const std::string& map_path) {
  BundleCheck r;
  std::shared_ptr<const SourceFile> bsrc;
  try {
    bsrc = SourceFile::read(bundle_path);
  } catch (const std::exception& e) {
    r.diags.error(nullptr, {}, e.what());
    return r;
  }
  bundle::BundleRead br = bundle::parse_bundle(bsrc);
  r.diags.append(br.diags);
  if (!br.bundle) return r;
  const bundle::Bundle& b = *br.bundle;
  BundleVerdict v;
  v.passed.push_back("well formed: format '" + b.format + "' version " + std::to_string(b.version));

  // Inputs and staleness.
  const std::string sp = spec_path.empty() ? b.spec.path : spec_path;
  const std::string mp = map_path.empty() ? b.map.path : map_path;
  std::shared_ptr<const SourceFile> spec_src, map_src;
  try {
    spec_src = SourceFile::read(sp);
    map_src = SourceFile::read(mp);
  } catch (const std::exception& e) {
    r.diags.error(nullptr, {}, std::string(e.what()) + " (pass --spec and --map to name the inputs)");
    return r;
  }
  bool stale = false;
  for (auto [name, path, src, want] :
       {std::tuple{"spec", sp, spec_src, b.spec.sha256}, std::tuple{"map", mp, map_src, b.map.sha256}}) {
    std::string now = sha256_hex(src->text());
    if (now != want) {
      v.violations.push_back(std::string("stale: the ") + name + " '" + path +
                             "' changed since the bundle was compiled (sha256 now " +
                             now.substr(0, 12) + "…, bundle " + want.substr(0, 12) +
                             "…); recompile it");
      stale = true;
    }
  }
  if (stale) {
    r.verdict = v;
    return r;
  }
  v.passed.push_back("not stale: spec and map hashes match");

  spec::MissionParse mparse = spec::parse_mission(spec_src);
  r.diags.append(mparse.diags);
  if (!mparse.mission) return r;
  const ltl::Formula task = mparse.mission->task;
  world::MapParse mload = world::load_map(map_src);
  if (!mload.map) {
    r.diags.append(mload.diags);
    return r;
  }
  world::World w(std::move(*mload.map));
  std::unique_ptr<world::Labeling> lab;
  try {
    lab = std::make_unique<world::Labeling>(w, ltl::atomic_propositions(task));
  } catch (const std::exception& e) {
    r.diags.error(spec_src, mparse.mission->task_span, e.what());
    return r;
  }

  // The lasso's shape.
  const bundle::Lasso& l = b.lasso;
  if (l.prefix.empty() || l.suffix.empty()) {
    v.violations.push_back("the lasso has an empty prefix or suffix");
    r.verdict = v;
    return r;
  }
  if (!(pt(l.prefix.back()) == pt(l.suffix.front())))
    v.violations.push_back("the prefix ends at " + xy(pt(l.prefix.back())) +
                           " but the suffix starts at " + xy(pt(l.suffix.front())));

  // Collision, every segment, loop closure included.
  std::size_t segments = 0, blocked = 0;
  if (!w.is_free(pt(l.prefix[0]))) {
    v.violations.push_back("the start " + xy(pt(l.prefix[0])) + " is in collision");
    ++blocked;
  }
  auto check_segment = [&](world::Point a, world::Point c, bool suffix, std::size_t i) {
    ++segments;
    if (w.is_motion_free(a, c)) return;
    ++blocked;
    v.violations.push_back("collision: " + segment_name(suffix, i, l.suffix.size()) + " from " +
                           xy(a) + " to " + xy(c) + " hits an obstacle or wall near " +
                           xy(first_collision(w, a, c)) + " (footprint radius " +
                           std::to_string(w.footprint_radius()).substr(0, 4) + " m)");
  };
  for (std::size_t i = 0; i + 1 < l.prefix.size(); ++i)
    check_segment(pt(l.prefix[i]), pt(l.prefix[i + 1]), false, i);
  for (std::size_t i = 0; i < l.suffix.size(); ++i)
    check_segment(pt(l.suffix[i]), pt(l.suffix[(i + 1) % l.suffix.size()]), true, i);
  if (!blocked)
    v.passed.push_back("collision-free: " + std::to_string(segments) +
                       " segments, the loop-closing one included");

  // The word and the task, by LTL semantics on the formula itself.
  SitedWord sw = lasso_word(l, *lab);
  bool sat = holds(task, sw.word);
  if (sat) {
    v.passed.push_back("the task holds on the lasso's word (" + std::to_string(sw.word.prefix.size()) +
                       " prefix letters, " + std::to_string(sw.word.cycle.size()) + " cycle letters)");
  } else {
    std::vector<ltl::Formula> cs =
        task.kind() == ltl::Op::kAnd ? task.children() : std::vector<ltl::Formula>{task};
    for (ltl::Formula c : cs) {
      if (holds(c, sw.word)) continue;
      std::string reason = why(c, sw);
      v.violations.push_back("the lasso's word violates '" + ltl::to_string(c) + "'" +
                             (reason.empty() ? "" : ": " + reason) + "; word: " +
                             automata::to_string(sw.word));
    }
  }

  // The bundle's automaton must agree (it drove the planner).
  automata::HoaParse hp = automata::parse_hoa(std::make_shared<const SourceFile>("bundle nba", b.nba_hoa));
  if (!hp.nba) {
    v.violations.push_back("the bundle's automaton does not read as HOA: " + render_to_string(hp.diags));
  } else {
    bool acc = accepts(*hp.nba, sw.word);
    if (acc != sat)
      v.violations.push_back(std::string("the bundle's automaton ") + (acc ? "accepts" : "rejects") +
                             " the lasso's word, which " + (sat ? "satisfies" : "violates") +
                             " the task: the automaton is wrong or was changed");
    else
      v.passed.push_back("the bundle's automaton agrees on the word");
  }

  // Subgoals: bindings, chaining, avoid sets.
  std::size_t before = v.violations.size();
  for (std::size_t k = 0; k < b.subgoals.size(); ++k) {
    const bundle::Subgoal& g = b.subgoals[k];
    std::string name = "subgoal " + std::to_string(k);
    if (k > 0 && g.from != b.subgoals[k - 1].to)
      v.violations.push_back(name + " starts in NBA state " + std::to_string(g.from) +
                             " but the previous one ends in " + std::to_string(b.subgoals[k - 1].to));
    if (hp.nba) {
      int cur = g.from;
      for (auto [a, c] : g.edges) {
        bool exists = a == cur && a >= 0 && static_cast<std::size_t>(a) < hp.nba->num_states() &&
                      std::any_of(hp.nba->out[static_cast<std::size_t>(a)].begin(),
                                  hp.nba->out[static_cast<std::size_t>(a)].end(),
                                  [&](const automata::NbaEdge& e) { return static_cast<int>(e.dst) == c; });
        if (!exists)
          v.violations.push_back(name + " fires NBA edge " + std::to_string(a) + " -> " +
                                 std::to_string(c) + ", which the automaton does not have from state " +
                                 std::to_string(cur));
        cur = c;
      }
    }
    spec::FormulaParse gp = spec::parse_formula(g.guard);
    if (!gp.formula) {
      v.violations.push_back(name + " has an unreadable guard '" + g.guard + "'");
      continue;
    }
    for (auto [ap, positive] : literals(gp.formula)) {
      if (!positive) continue;
      const ltl::Proposition& p = ap.prop();
      bool region = !p.is_bound_object() && w.map().find_region(p.name);
      bool found = false;
      for (const bundle::Target& t : g.targets) {
        if (region && t.kind == "region" && t.name == p.name) found = true;
        if (region || (t.kind != "instance" && t.kind != "explore")) continue;
        std::string cls = p.is_bound_object() ? p.object_class : p.name;
        if (t.kind == "explore") {
          found = found || t.object_class == cls;
          continue;
        }
        const world::ObjectInstance* o = w.map().find_object(t.name);
        if (!o) {
          v.violations.push_back(name + " targets instance '" + t.name + "', which the map does not have");
          found = true;
        } else if (o->object_class == cls) {
          if (p.is_bound_object() && !w.region_formula_holds(p.binding, o->position))
            v.violations.push_back("wrong binding: " + name + " targets '" + t.name + "' at " +
                                   xy(o->position) + " for '" + p.name + "', but it is not in " +
                                   ltl::binding_to_string(p.binding));
          found = true;
        }
      }
      if (!found)
        v.violations.push_back(name + " needs '" + p.name + "' but no target of the right " +
                               (region ? "region" : "class") + " is given");
    }
    // The label where the subgoal fires satisfies the literals its edges need
    // (at `locate` itself, or just past it: a firing label starts there).
    {
      std::vector<std::pair<ltl::Formula, bool>> lits = literals(gp.formula);
      std::vector<ltl::Formula> aps;
      for (auto& [ap, pos] : lits) aps.push_back(ap);
      if (!aps.empty()) {
        world::Labeling glab(w, aps);
        world::Point at = pt(g.locate);
        world::Point from = g.path.size() >= 2 ? pt(g.path[g.path.size() - 2]) : at;
        double len = world::distance(from, at);
        world::Point past = len > 0 ? world::lerp(from, at, 1 + 1e-4 / len) : at;
        auto satisfied = [&](world::Point p) {
          world::Label l = glab.label_at(p);
          for (std::size_t j = 0; j < lits.size(); ++j)
            if ((((l >> j) & 1) != 0) != lits[j].second) return false;
          return true;
        };
        if (!satisfied(at) && !satisfied(past))
          v.violations.push_back(name + " fires at " + xy(at) + " where the map's label does not satisfy '" +
                                 g.guard + "'");
      }
    }
    // Avoid set along the subgoal's path.
    std::vector<ltl::Formula> avoid;
    for (const std::string& a : g.avoid) {
      spec::FormulaParse ap = spec::parse_formula(a);
      if (ap.formula && ap.formula.kind() == ltl::Op::kAp) avoid.push_back(ap.formula);
    }
    if (!avoid.empty()) {
      world::Labeling alab(w, avoid);
      for (std::size_t i = 0; i + 1 < g.path.size(); ++i) {
        world::Point a = pt(g.path[i]), c = pt(g.path[i + 1]);
        for (const world::LabelChange& ch : alab.label_changes(a, c))
          if (ch.label) {
            std::string which;
            for (std::size_t j = 0; j < avoid.size(); ++j)
              if ((ch.label >> j) & 1) which += (which.empty() ? "'" : ", '") + avoid[j].ap_name() + "'";
            v.violations.push_back(name + " passes through " + which + " near " +
                                   xy(world::lerp(a, c, ch.t)) + ", which NBA state " +
                                   std::to_string(g.from) + " forbids before the target");
            i = g.path.size();
            break;
          }
      }
    }
  }
  if (v.violations.size() == before)
    v.passed.push_back(std::to_string(b.subgoals.size()) +
                       " subgoals: targets satisfy their bindings, NBA edges chain, avoid sets hold");
  r.verdict = v;
  return r;
}

}  // namespace vrpc::verify
