#include "verify/bundle_check.h"

#include <cmath>
#include <sstream>

#include "compiler/automata/hoa.h"
#include "compiler/bundle/bundle.h"
#include "compiler/common/sha256.h"
#include "compiler/ltl/print.h"
#include "compiler/spec/parse.h"
#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/guard.h"
#include "compiler/world/task_labeling.h"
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

/// The index of the proposition named `name` among `aps`, or nullopt.
std::optional<std::size_t> ap_index(const std::vector<ltl::Formula>& aps, const std::string& name) {
  for (std::size_t i = 0; i < aps.size(); ++i)
    if (aps[i].ap_name() == name) return i;
  return std::nullopt;
}

/// A guard written as a cube (`a & !b`, `1`) over `aps`, or nullopt when it
/// does not read as one or names a proposition not in `aps`.
std::optional<automata::Cube> parse_cube(const std::string& text, const std::vector<ltl::Formula>& aps) {
  spec::FormulaParse gp = spec::parse_formula(text);
  if (!gp.formula) return std::nullopt;
  if (gp.formula.kind() == ltl::Op::kTrue) return automata::Cube{};
  automata::Cube c;
  std::vector<ltl::Formula> parts =
      gp.formula.kind() == ltl::Op::kAnd ? gp.formula.children() : std::vector<ltl::Formula>{gp.formula};
  for (ltl::Formula l : parts) {
    bool pos = l.kind() == ltl::Op::kAp;
    if (!pos && !(l.kind() == ltl::Op::kNot && l[0].kind() == ltl::Op::kAp)) return std::nullopt;
    std::optional<std::size_t> i = ap_index(aps, (pos ? l : l[0]).ap_name());
    if (!i) return std::nullopt;
    (pos ? c.pos : c.neg) |= automata::Letter{1} << *i;
  }
  return c;
}

/// The BDD of a cube over `aps`.
bdd cube_bdd(const automata::Cube& c, const std::vector<ltl::Formula>& aps) {
  bdd out = bddtrue;
  for (std::size_t i = 0; i < aps.size(); ++i) {
    if ((c.pos >> i) & 1) out &= automata::bdd_of_ap(aps[i]);
    if ((c.neg >> i) & 1) out &= !automata::bdd_of_ap(aps[i]);
  }
  return out;
}

/// The edge a -> b of `nba`, or null.
const automata::NbaEdge* nba_edge(const automata::Nba& nba, int a, int b) {
  if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= nba.num_states()) return nullptr;
  for (const automata::NbaEdge& e : nba.out[static_cast<std::size_t>(a)])
    if (static_cast<int>(e.dst) == b) return &e;
  return nullptr;
}

/// Targets, bindings and exploration of one subgoal.
void check_targets(const bundle::Subgoal& g, const std::string& name, ltl::Formula guard,
                   const world::World& w, BundleVerdict& v) {
  bool explores = false;
  for (const bundle::Target& t : g.targets) explores = explores || t.kind == "explore";
  if (explores != g.relies_on_exploration)
    v.violations.push_back(name + " has relies_on_exploration " +
                           (g.relies_on_exploration ? "true" : "false") + " but " +
                           (explores ? "an" : "no") + " 'explore' target");
  for (auto [ap, positive] : literals(guard)) {
    if (!positive) continue;
    const ltl::Proposition& p = ap.prop();
    bool region = !p.is_bound_object() && w.map().find_region(p.name);
    bool exploring = !region && world::planned_by_exploration(w, ap);
    bool found = false;
    for (const bundle::Target& t : g.targets) {
      if (region && t.kind == "region" && t.name == p.name) found = true;
      if (region || (t.kind != "instance" && t.kind != "explore")) continue;
      std::string cls = p.is_bound_object() ? p.object_class : p.name;
      if (t.kind == "explore") {
        if (t.object_class != cls) continue;
        found = true;
        if (!exploring)
          v.violations.push_back(name + " explores for '" + p.name +
                                 "', which has a qualifying prior instance on the map");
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
}

/// The subgoals as a run of the bundle's automaton on the lasso's word
/// (docs/BUNDLE.md, "Subgoals"): every letter between two fired edges is
/// read by the self-loop of the state the NBA waits in, every fired edge
/// is read on its letter, where the bundle says, on a cube of the edge's
/// guard; the guard of a subgoal is the cube of its first edge read at
/// `locate`; avoid sets hold on the letters read while waiting; the run
/// comes back to the state it had after the prefix and visits an accepting
/// state on the cycle.
void check_subgoals(const bundle::Bundle& b, const world::World& w, const automata::Nba* nba,
                    BundleVerdict& v) {
  const std::size_t before = v.violations.size();
  for (std::size_t k = 0; k < b.subgoals.size(); ++k) {
    const bundle::Subgoal& g = b.subgoals[k];
    std::string name = "subgoal " + std::to_string(k);
    if (k > 0 && g.from != b.subgoals[k - 1].to)
      v.violations.push_back(name + " starts in NBA state " + std::to_string(g.from) +
                             " but the previous one ends in " + std::to_string(b.subgoals[k - 1].to));
    spec::FormulaParse gp = spec::parse_formula(g.guard);
    if (!gp.formula) {
      v.violations.push_back(name + " has an unreadable guard '" + g.guard + "'");
      continue;
    }
    check_targets(g, name, gp.formula, w, v);
  }
  if (!nba) return;
  const std::vector<ltl::Formula>& aps = nba->aps;
  // Bundles written before `fired` existed: only the chain of edges.
  bool has_fired = true;
  for (const bundle::Subgoal& g : b.subgoals) has_fired = has_fired && g.fired.size() == g.edges.size();
  if (!has_fired) {
    for (std::size_t k = 0; k < b.subgoals.size(); ++k) {
      int cur = b.subgoals[k].from;
      for (auto [a, c] : b.subgoals[k].edges) {
        if (a != cur || !nba_edge(*nba, a, c))
          v.violations.push_back("subgoal " + std::to_string(k) + " fires NBA edge " + std::to_string(a) +
                                 " -> " + std::to_string(c) +
                                 ", which the automaton does not have from state " + std::to_string(cur));
        cur = c;
      }
    }
    v.notes.push_back("the subgoals list no fired letters (a bundle from an older vrpc): only their "
                      "chain of NBA edges was checked, not their guards and avoid sets on the word");
    if (v.violations.size() == before)
      v.passed.push_back(std::to_string(b.subgoals.size()) +
                         " subgoals: targets satisfy their bindings, NBA edges chain");
    return;
  }

  // The word over the automaton's propositions, the planner's letters.
  world::TaskLabeling lab(w, aps);
  SitedWord sw = lasso_word(b.lasso, lab);
  const std::size_t nu = sw.word.prefix.size(), n = nu + sw.word.cycle.size();
  auto letter = [&](std::size_t j) { return sw.word.at(j); };
  auto where = [&](std::size_t j) { return xy(sw.sites[j].at); };
  auto set = [&](automata::Letter l) { return automata::letter_set_string(l, aps); };
  int cur = static_cast<int>(nba->initial);
  std::size_t pos = 0;  // the next letter to read
  std::optional<int> after_prefix;
  bool accepting_on_cycle = false;
  bool broken = false;
  auto after = [&](std::size_t j) {
    if (j + 1 == nu) after_prefix = cur;
    if (j >= nu && nba->accepting[static_cast<std::size_t>(cur)]) accepting_on_cycle = true;
  };
  // Reads letters pos..upto-1 on the self-loop of `cur`; `avoid` must stay false.
  auto wait = [&](std::size_t upto, const std::string& name, automata::Letter avoid) {
    for (; pos < upto && !broken; ++pos) {
      const automata::Letter l = letter(pos);
      const automata::NbaEdge* loop = nba_edge(*nba, cur, cur);
      if (!loop || !eval_guard(loop->guard, aps, l)) {
        v.violations.push_back(name + ": the letter " + set(l) + " read at " + where(pos) +
                               " leaves NBA state " + std::to_string(cur) +
                               (loop ? " (its self-loop refuses it)" : " (it has no self-loop)") +
                               " before the subgoal's next edge");
        broken = true;
        return;
      }
      if (automata::Letter bad = l & avoid) {
        std::string which;
        for (std::size_t i = 0; i < aps.size(); ++i)
          if ((bad >> i) & 1) which += (which.empty() ? "'" : ", '") + aps[i].ap_name() + "'";
        v.violations.push_back(name + " passes through " + which + " near " + where(pos) +
                               ", which NBA state " + std::to_string(cur) + " forbids before the target");
        avoid = 0;  // once per subgoal
      }
      after(pos);
    }
  };
  for (std::size_t k = 0; k < b.subgoals.size() && !broken; ++k) {
    const bundle::Subgoal& g = b.subgoals[k];
    const std::string name = "subgoal " + std::to_string(k);
    automata::Letter avoid = 0;
    for (const std::string& a : g.avoid) {
      if (std::optional<std::size_t> i = ap_index(aps, a))
        avoid |= automata::Letter{1} << *i;
      else
        v.violations.push_back(name + " avoids '" + a + "', which is not a proposition of the automaton");
    }
    if (g.from != cur) {
      v.violations.push_back(name + " starts in NBA state " + std::to_string(g.from) +
                             " but the run on the lasso's word is in state " + std::to_string(cur) +
                             " there");
      broken = true;
      break;
    }
    // The first edge read at `locate` (a hold subgoal has none).
    std::optional<std::size_t> fire;
    for (std::size_t i = 0; i < g.fired.size() && !fire; ++i)
      if (world::distance(pt(g.fired[i].at), pt(g.locate)) <= 1e-6) fire = i;
    if (!g.fired.empty() && !fire) {
      v.violations.push_back(name + " reads none of its edges' letters at its locate " + xy(pt(g.locate)));
      broken = true;
      break;
    }
    for (std::size_t i = 0; i < g.fired.size() && !broken; ++i) {
      const bundle::FiredEdge& f = g.fired[i];
      const std::string edge = "NBA edge " + std::to_string(f.from) + " -> " + std::to_string(f.to);
      if (f.letter < 0 || static_cast<std::size_t>(f.letter) < pos || static_cast<std::size_t>(f.letter) >= n) {
        v.violations.push_back(name + " fires " + edge + " on letter " + std::to_string(f.letter) +
                               ", which is not after letter " + std::to_string(pos) +
                               " in the lasso's word of " + std::to_string(n) + " letters");
        broken = true;
        break;
      }
      const std::size_t j = static_cast<std::size_t>(f.letter);
      wait(j, name, i == *fire ? avoid : 0);  // avoid: while waiting for the firing at locate
      if (broken) break;
      const automata::Letter l = letter(j);
      if (world::distance(sw.sites[j].at, pt(f.at)) > 1e-6)
        v.violations.push_back(name + " says letter " + std::to_string(j) + " is read at " + xy(pt(f.at)) +
                               ", but the lasso's word reads it at " + where(j));
      const automata::NbaEdge* e = nba_edge(*nba, f.from, f.to);
      if (f.from != cur || !e) {
        v.violations.push_back(name + " fires " + edge + ", which the automaton does not have from state " +
                               std::to_string(cur));
        broken = true;
        break;
      }
      if (!eval_guard(e->guard, aps, l)) {
        v.violations.push_back(name + ": the guard of " + edge + " does not hold on the letter " + set(l) +
                               " the lasso's word reads at " + where(j));
        broken = true;
        break;
      }
      std::optional<automata::Cube> c = parse_cube(f.guard, aps);
      if (!c)
        v.violations.push_back(name + " lists '" + f.guard + "' for " + edge +
                               ", which is not a cube over the automaton's propositions");
      else if ((cube_bdd(*c, aps) & !e->guard) != bddfalse)
        v.violations.push_back(name + " lists '" + f.guard + "' for " + edge +
                               ", which is not a cube of that edge's guard");
      else if (!c->holds(l))
        v.violations.push_back(name + " lists '" + f.guard + "' for " + edge + ", which the letter " +
                               set(l) + " read at " + where(j) + " does not satisfy");
      if (i == *fire) {
        std::optional<automata::Cube> gc = parse_cube(g.guard, aps);
        if (!gc || !gc->holds(l))
          v.violations.push_back(name + " fires at " + xy(pt(g.locate)) + " where the lasso's word reads " +
                                 set(l) + ", which does not satisfy '" + g.guard + "'");
        else if (c && (gc->pos != c->pos || gc->neg != c->neg))
          v.violations.push_back(name + "'s guard '" + g.guard + "' is not the cube '" + f.guard +
                                 "' of its first edge read at locate");
        if ((j < nu) != (g.phase == "prefix"))
          v.violations.push_back(name + " is in the " + g.phase + " but fires on a letter of the " +
                                 (j < nu ? "prefix" : "cycle"));
      }
      cur = f.to;
      pos = j + 1;
      after(j);
    }
    if (!broken && g.to != cur) {
      v.violations.push_back(name + " ends in NBA state " + std::to_string(g.to) + " but its edges end in " +
                             std::to_string(cur));
      broken = true;
    }
    if (!broken && g.fired.empty()) wait(n, name, avoid);  // hold: the rest of the word
  }
  if (!broken) wait(n, "after the last subgoal", 0);
  if (!broken && after_prefix && *after_prefix != cur)
    v.violations.push_back("the subgoals end the cycle in NBA state " + std::to_string(cur) +
                           " but began it in " + std::to_string(*after_prefix) + ": the suffix would not repeat");
  if (!broken && !accepting_on_cycle)
    v.violations.push_back("the subgoals' run visits no accepting NBA state on the cycle");
  if (v.violations.size() == before)
    v.passed.push_back(std::to_string(b.subgoals.size()) +
                       " subgoals: targets satisfy their bindings; read letter by letter on the "
                       "lasso's word, their edges, guards and avoid sets form an accepting run of "
                       "the bundle's automaton");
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
  std::unique_ptr<world::TaskLabeling> lab;
  try {
    lab = std::make_unique<world::TaskLabeling>(w, ltl::atomic_propositions(task));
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
  // Propositions planned by exploration: the word takes them to hold
  // wherever their binding holds (world::TaskLabeling), as the planner did.
  std::string explored;
  for (std::size_t i = 0; i < lab->props().size(); ++i)
    if (lab->exploring(i)) explored += (explored.empty() ? "" : ", ") + ltl::to_string(lab->props()[i]);
  if (!explored.empty()) {
    std::string relying;
    for (const bundle::Subgoal& g : b.subgoals)
      if (g.relies_on_exploration) relying += (relying.empty() ? "" : ", ") + std::to_string(g.index);
    v.notes.push_back("planned by exploration: " + explored +
                      " (no qualifying prior instance on the map; taken to hold wherever the "
                      "binding holds, everywhere when unbound); " +
                      (relying.empty() ? std::string("no subgoal relies on it")
                                       : "subgoals relying on it: " + relying) +
                      "; the runtime must find the object");
  }
  if (sat) {
    v.passed.push_back("the task holds on the lasso's word (" + std::to_string(sw.word.prefix.size()) +
                       " prefix letters, " + std::to_string(sw.word.cycle.size()) + " cycle letters" +
                       (explored.empty() ? std::string() : ", under exploration for " + explored) +
                       ")");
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

  // Subgoals: bindings, chaining, and the run they describe on the word.
  check_subgoals(b, w, hp.nba ? &*hp.nba : nullptr, v);
  r.verdict = v;
  return r;
}

}  // namespace vrpc::verify
