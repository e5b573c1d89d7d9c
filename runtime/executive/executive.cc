#include "runtime/executive/executive.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <queue>
#include <sstream>

#include "runtime/control/gait_selector.h"
#include "runtime/executive/label_field.h"
#include "runtime/executive/nba_runs.h"
#include "runtime/executive/product.h"
#include "runtime/executive/search_coverage.h"
#include "runtime/executive/shield.h"
#include "runtime/perception/perception.h"

namespace vrpc::executive {

using world::Point;
using json = nlohmann::json;

std::string to_string(OutcomeKind k) {
  switch (k) {
    case OutcomeKind::kCompleted:
      return "completed";
    case OutcomeKind::kInfeasible:
      return "infeasible";
    case OutcomeKind::kTimeout:
      return "timeout";
    case OutcomeKind::kStuck:
      return "stuck";
    case OutcomeKind::kViolated:
      return "violated";
    case OutcomeKind::kFallen:
      return "fallen";
  }
  return "timeout";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kLookahead = 0.4;  ///< metres along the path for pure pursuit
constexpr double kRestingAfter = 10.0;  ///< seconds a person stands still before routes go around her
constexpr int kPeopleWaits = 12;       ///< `blocked` waits for people before they count as attempts
constexpr double kPersonRadius = 0.2;  ///< metres: a person's body around the position perception gives (the cylinder rule's)

double round3(double v) {
  return std::round(v * 1000.0) / 1000.0;
}
json xy(Point p) {
  return json::array({round3(p.x), round3(p.y)});
}

double wrap_angle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

}  // namespace

struct Executive::Impl {
  Impl(Executive& ex)
      : ex(ex),
        mission(ex.mission_),
        grid(mission.world()),
        field(mission, grid),
        product(mission, field, grid),
        runs(mission),
        coverage(mission.world(), grid, coverage_params(ex.opt_)),
        perception(config(), priors(mission, config())) {
    ex.knowledge_.person_classes = config().person_classes;
    envelope = ex.backend_.envelope();
    margin_mask.assign(static_cast<std::size_t>(grid.width() * grid.height()), 0);
    for (int c = 0; c < grid.width() * grid.height(); ++c)
      margin_mask[static_cast<std::size_t>(c)] = grid.free_exact(c) && !grid.free(c);
  }

  /// Perception's parameters for the executive: a person seen away from the
  /// known one is a new person unless the known one was found missing (so a
  /// second nurse in the corridor does not drag the map's nurse out of A).
  static perception::PerceptionConfig config() {
    perception::PerceptionConfig c;
    c.world.relocate_movables = false;
    return c;
  }

  /// The search's parameters from the run options.
  static CoverageParams coverage_params(const RunOptions& o) {
    CoverageParams p;
    p.target_fraction = o.search_coverage;
    return p;
  }

  /// The map's instances as perception's priors.
  static std::vector<perception::PriorInstance> priors(const MissionModel& m,
                                                       const perception::PerceptionConfig& c) {
    std::vector<perception::PriorInstance> out;
    for (const world::ObjectInstance& o : m.world().map().objects) {
      perception::PriorInstance p;
      p.id = o.id;
      p.object_class = o.object_class;
      p.position = {o.position.x, o.position.y};
      p.radius = o.radius;
      p.movable = o.movable;
      // A person is only expected to be named when most of the body is in view.
      if (std::find(c.person_classes.begin(), c.person_classes.end(), o.object_class) !=
          c.person_classes.end())
        p.extent = 1.7, p.height = 1.0;
      out.push_back(p);
    }
    return out;
  }

  Executive& ex;
  const MissionModel& mission;
  NavGrid grid;
  LabelField field;
  Product product;
  NbaRuns runs;
  SearchCoverage coverage;
  perception::Perception perception;
  backends::MotionEnvelope envelope;

  // NBA and plan.
  State q = 0;  // the committed run's state (one of runs.states())
  std::optional<Letter> letter;
  std::deque<PlanStep> plan;
  std::vector<PlanStep> suffix_template;
  std::size_t edge_k = 0;  // edges of plan.front() fired so far
  bool prefix_done = false;
  int visits_seen = 0;  // accepting visits of the committed run counted so far
  Outcome out;
  std::optional<Outcome> finished;

  // Target bookkeeping for plan.front().
  double arrived_at = -1;  // time of arrival at the target, -1 when not there
  double spin_start = -1;  // exploration: time the look-around began
  std::optional<Viewpoint> viewpoint;  // exploration: where the next look-around is
  State standing_for = -1;             // the state the search's standing was set for
  int viewpoints_done = 0;             // look-arounds in the current search
  int futile_turns = 0;                // look-arounds in a row that showed next to nothing
  double seen_before_turn = 0;         // the region's fraction seen when the look-around began
  std::vector<std::string> thorough;   // regions being searched a second time, thoroughly
  /// Gate refusals of each instance since the NBA state last changed: after
  /// kMaxRefusals an instance stays missing until the next transition (it is
  /// seen, yet its label is never observed where it should be).
  std::map<std::string, int> refusals;
  static constexpr int kMaxRefusals = 3;
  int blocked_events = 0;  // `blocked` events since the last transition
  int people_waits = 0;    // of them, waits for people in the way (they move; up to kPeopleWaits)
  /// Instances people stand in the way of: other targets first, until then.
  std::map<std::string, double> deferred;

  // Navigation.
  std::vector<Point> path;      // waypoints, the robot's position first
  Point nav_goal{kInf, kInf};   // where the step's letter is expected to be read
  bool nav_goal_deep = false;   // nav_goal is a place near the instance, past where the letter is first read
  double nav_cost = kInf;       // metres of the current path (product search)
  std::uint64_t path_version = ~std::uint64_t{0};  // field version the path was planned on
  double last_plan = -kInf;
  double best_goal_dist = kInf;
  double last_progress = 0;
  double no_path_since = -1;
  std::vector<DiscObstacle> obstacles;  // discs the robot's centre keeps out of (update_obstacles)
  std::vector<DiscObstacle> tight_obstacles;  // the same, people with a small margin
  std::vector<DiscObstacle> fixed_obstacles;  // fixed objects seen only (no people: routes and infeasibility)
  std::vector<DiscObstacle> still_obstacles;  // fixed objects and people standing still (navigation, level 2)
  std::vector<DiscObstacle> resting_people;   // people seen standing still for kRestingAfter or more
  std::vector<std::uint8_t> margin_mask;      // cells where the footprint fits, but not its margin
  std::vector<std::uint8_t> fixed_mask;       // cells inside fixed_obstacles (fixed_blocked())
  std::vector<std::uint8_t> fixed_exact_mask;  // the same, margin cells open (fixed_blocked(true))
  std::vector<DiscObstacle> masked_fixed, masked_resting;  // what the masks were computed from
  bool masks_valid = false;
  std::vector<std::uint8_t> resting_mask;       // fixed_mask and the cells of resting_people
  std::vector<std::uint8_t> resting_exact_mask;  // fixed_exact_mask and the same
  double blocked_since = -1;            // the backend has reported kBlocked since then
  double recover_until = -1;            // backing off until then
  int contacts_here = 0;                // contacts in a row near the same place
  Point last_contact{kInf, kInf};
  std::uint64_t greedy_version = ~std::uint64_t{0};
  double greedy_time = -kInf;

  // The shield.
  double last_shield_event = -kInf;
  /// Commands the shield refused since the robot last made progress.
  long shield_since_progress = 0;
  Point prev_pos;  // the robot's position at the previous control step

  // Gait selection (control::GaitSelector: the paper's rule with hysteresis).
  control::GaitSelector gait_selector;
  std::map<std::string, double> still_since;  // person id → since when it has not moved

  // Logging and statistics.
  double last_pose_log = -kInf;
  long frames = 0;
  double perception_us = 0;
  Point last_pos;

  // ---------------------------------------------------------------- helpers
  double now() const { return ex.backend_.time(); }
  Point pos() const { return ex.backend_.pose().position(); }
  void emit(const std::string& type, json fields = json::object()) {
    ex.log_.emit(now(), type, std::move(fields));
  }
  json target_json(const StepTarget& t) const {
    json j = {{"kind", to_string(t.kind)}, {"at", xy(t.point)}};
    if (!t.id.empty()) j["id"] = t.id;
    if (!t.region.empty()) j["region"] = t.region;
    if (t.prop >= 0) j["prop"] = mission.props()[static_cast<std::size_t>(t.prop)].name;
    return j;
  }
  json step_json(const PlanStep& s) const {
    json edges = json::array();
    for (auto [a, b] : s.edges) edges.push_back(json::array({a, b}));
    return {{"from", s.from},
            {"to", s.to},
            {"edges", edges},
            {"target", target_json(s.target)},
            {"phase", s.suffix ? "suffix" : "prefix"},
            {"subgoal", s.subgoal}};
  }
  void finish(OutcomeKind k, std::string reason) {
    if (finished) return;
    out.kind = k;
    out.reason = std::move(reason);
    out.time = now();
    out.final_state = q;
    finished = out;
  }
  /// The NBA states the runs are in, the committed one first.
  std::vector<State> run_states() const {
    std::vector<State> s{q};
    for (State r : runs.states())
      if (r != q) s.push_back(r);
    return s;
  }
  Product::Start start_here(std::vector<State> states) const {
    return Product::Start{std::move(states), pos(), letter.value_or(0)};
  }
  /// The knowledge changed: the field follows (the product refreshes lazily).
  void sync_field() {
    field.update(ex.knowledge_);
    if (product.version() != field.version()) product.refresh();
  }

  // ------------------------------------------------------------ the plan
  /// The proposition of `mission` a bundle target stands for among the
  /// positive literals of guard (a, b), or -1.
  int target_prop(const bundle::Target& t, State a, State b) const {
    const automata::CubeGuard* g = mission.guard(a, b);
    for (std::size_t i = 0; i < mission.props().size(); ++i) {
      const PropInfo& p = mission.props()[i];
      bool match = t.kind == "region" ? p.is_region && p.region == t.name
                                      : !p.is_region && p.object_class == t.object_class;
      if (!match) continue;
      if (!g) return static_cast<int>(i);
      for (const automata::Cube& c : g->cubes)
        if ((c.pos >> i) & 1) return static_cast<int>(i);
    }
    return -1;
  }

  /// The steps of the bundle's subgoals.
  std::vector<PlanStep> bundle_steps(bool suffix) const {
    std::vector<PlanStep> steps;
    for (const bundle::Subgoal& sg : mission.bundle().subgoals) {
      if ((sg.phase == "suffix") != suffix) continue;
      PlanStep s;
      s.from = sg.from;
      s.to = sg.to;
      for (auto [a, b] : sg.edges) s.edges.push_back({a, b});
      if (s.edges.empty()) s.edges.push_back({s.from, s.from});  // hold: a visit by the self-loop
      s.suffix = suffix;
      s.subgoal = sg.index;
      s.target.point = s.target.fire = {sg.locate.x, sg.locate.y};
      auto [la, lb] = s.edges.back();
      for (const bundle::Target& t : sg.targets) {
        if (t.kind == "instance") {
          s.target.kind = StepTarget::Kind::kInstance;
          s.target.id = t.name;
          s.target.point = {t.position.x, t.position.y};
        } else if (t.kind == "region") {
          s.target.kind = StepTarget::Kind::kRegion;
          s.target.region = t.name;
        } else if (t.kind == "explore") {
          s.target.kind = StepTarget::Kind::kExplore;
        } else {
          continue;
        }
        s.target.prop = target_prop(t, la, lb);
        if (s.target.kind == StepTarget::Kind::kExplore && s.target.prop >= 0) {
          for (const world::Region* r : field.search_regions(s.target.prop, s.target.fire))
            s.target.region = r->name;
          if (s.target.region.empty())
            for (const world::Region* r : mission.world().regions_at(s.target.fire)) s.target.region = r->name;
        }
        break;  // one target per step (the first positive proposition)
      }
      steps.push_back(s);
    }
    return steps;
  }

  void reset_navigation() {
    arrived_at = -1;
    spin_start = -1;
    viewpoint.reset();
    path.clear();
    nav_goal = {kInf, kInf};
    nav_cost = kInf;
    best_goal_dist = kInf;
    last_progress = now();
    no_path_since = -1;
  }

  void start_step() {
    reset_navigation();
    if (!plan.empty()) emit("step", step_json(plan.front()));
  }

  /// Fills the plan when it ran out (after an accepting visit).
  void refill() {
    if (!plan.empty() || finished) return;
    if (!suffix_template.empty() && suffix_template.front().from == q) {
      for (const PlanStep& s : suffix_template) plan.push_back(s);
    } else if (!reroute_from_scratch("the plan ran out")) {
      return;
    }
    edge_k = 0;
    start_step();
  }

  /// The target a product path sets for the letter read at node `v` taking
  /// `from` to `to` (`find`: the proposition an optimistic find adds, -1 none).
  StepTarget target_at(const ProductNode& v, State from, State to, int find) const {
    StepTarget t;
    const Point c = grid.centre(v.cell);
    t.point = t.fire = c;
    if (find >= 0) {
      t.kind = StepTarget::Kind::kExplore;
      t.prop = find;
      std::vector<const world::Region*> regs = field.search_regions(find, c);
      if (!regs.empty()) t.region = regs.front()->name;
      return t;
    }
    const Letter l = field.label_of_cell(v.cell).may;
    const automata::CubeGuard* g = mission.guard(from, to);
    const automata::Cube* cube = nullptr;
    if (g)
      for (const automata::Cube& cu : g->cubes)
        if (cu.holds(l)) {
          cube = &cu;
          break;
        }
    if (!cube) return t;
    // Objects first (the thing to look at), then regions.
    for (Letter b = cube->pos; b; b &= b - 1) {
      int i = __builtin_ctzll(b);
      if (mission.props()[static_cast<std::size_t>(i)].is_region) continue;
      std::vector<const KnownInstance*> prov = field.providers(i, c);
      if (prov.empty()) continue;
      t.kind = StepTarget::Kind::kInstance;
      t.prop = i;
      t.id = prov.front()->id;
      t.point = prov.front()->position;
      return t;
    }
    for (Letter b = cube->pos; b; b &= b - 1) {
      int i = __builtin_ctzll(b);
      const PropInfo& p = mission.props()[static_cast<std::size_t>(i)];
      if (!p.is_region) continue;
      t.kind = StepTarget::Kind::kRegion;
      t.prop = i;
      t.region = p.region;
      return t;
    }
    return t;
  }

  /// The steps of a product path to an accepting visit: one per letter that
  /// changes the state, and the final (visiting) letter.
  std::vector<PlanStep> to_steps(const ProductPath& p) const {
    std::vector<PlanStep> steps;
    for (std::size_t i = 0; i < p.reads.size(); ++i) {
      const ReadEvent& e = p.reads[i];
      const bool last = i + 1 == p.reads.size();
      if (e.from == e.to && !last) continue;  // travel
      PlanStep s;
      s.from = e.from;
      s.to = e.to;
      s.edges = {{e.from, e.to}};
      s.target = target_at(p.nodes[static_cast<std::size_t>(e.index)], e.from, e.to, e.search_prop);
      s.suffix = prefix_done;
      steps.push_back(s);
    }
    return steps;
  }

  /// Commits to another run of the NBA on the same word.
  void switch_run(State r, const std::string& why) {
    if (r == q) return;
    emit("switch", {{"from", q}, {"to", r}, {"reason", why}});
    q = r;
    refusals.clear();
  }

  /// The cheapest route to the next accepting visit over the product: the
  /// known world first, then exploring for what has no known instance, then
  /// exploring for anything.
  std::optional<ProductPath> best_route(std::vector<State> states) {
    Product::Start st = start_here(std::move(states));
    for (bool resting : {true, false}) {
      if (!resting && resting_people.empty()) break;
      for (bool narrow : {false, true})
        for (SearchMode m : {SearchMode::kNone, SearchMode::kUnknown, SearchMode::kAny})
          if (std::optional<ProductPath> r =
                  product.route_to_acceptance(st, m, fixed_blocked(narrow, resting)))
            return r;
    }
    return std::nullopt;
  }

  /// Before giving up: the regions searched at the usual coverage are
  /// searched again, thoroughly (what a person hid, what the first pass left
  /// unseen). False when every searched region was already searched so.
  bool reopen_searched_regions() {
    std::vector<std::string> reopen;
    for (const std::string& r : ex.knowledge_.searched_regions())
      if (!ex.knowledge_.exhausted(r)) reopen.push_back(r);
    if (reopen.empty()) return false;
    json names = json::array();
    for (const std::string& r : reopen) {
      ex.knowledge_.reopen(r);
      coverage.forget_visited(r);
      thorough.push_back(r);
      names.push_back(r);
    }
    emit("research", {{"regions", names}, {"reason", "nothing left to search at the usual coverage"}});
    sync_field();
    return true;
  }

  bool reroute_from_scratch(const std::string& why) {
    std::optional<ProductPath> r = best_route(run_states());
    while (!r && reopen_searched_regions()) r = best_route(run_states());
    if (!r) {
      std::string states;
      for (State s : runs.states()) states += (states.empty() ? "" : ", ") + std::to_string(s);
      finish(OutcomeKind::kInfeasible,
             "no accepting cycle is reachable from NBA state(s) " + states +
                 " in the product of the automaton with the known world and the unsearched "
                 "regions (" + why + ")");
      return false;
    }
    if (!r->nodes.empty()) switch_run(r->nodes.front().q, "the only runs with a way to acceptance");
    plan.clear();
    for (PlanStep& s : to_steps(*r)) plan.push_back(s);
    json order = json::array();
    for (const PlanStep& s : plan) order.push_back(target_json(s.target));
    emit("reroute", {{"reason", why}, {"new_cost", round3(r->cost)}, {"order", order}});
    return true;
  }

  /// The accept filter of a step's goal letter (see plan_path()).
  std::function<bool(int, int)> accept_for(const StepTarget& t) const {
    switch (t.kind) {
      case StepTarget::Kind::kInstance: {
        const KnownInstance* k = ex.knowledge_.find(t.id);
        if (!k || k->missing) return [](int, int) { return false; };
        Point at = k->position;
        double r = k->radius;
        return [this, at, r](int cell, int find) {
          return find < 0 && world::distance(grid.centre(cell), at) <= r + 1e-9;
        };
      }
      case StepTarget::Kind::kExplore: {
        int prop = t.prop;
        std::string region = t.region;
        return [this, prop, region](int cell, int find) {
          if (find != prop) return false;
          if (region.empty()) return true;
          for (const world::Region* r : field.search_regions(prop, grid.centre(cell)))
            if (r->name == region) return true;
          return false;
        };
      }
      default:
        return [](int, int find) { return find < 0; };
    }
  }

  /// The goal of edge k of step s: the step's target for its last edge;
  /// earlier edges (read on the way, e.g. leaving a place) anywhere.
  std::pair<Product::ReachGoal, std::function<bool(int, int)>> goal_of(const PlanStep& s,
                                                                      std::size_t k) const {
    auto [a, b] = s.edges[k];
    if (k + 1 < s.edges.size())
      return {Product::ReachGoal{a, b, SearchMode::kNone, -1}, [](int, int find) { return find < 0; }};
    const bool explore = s.target.kind == StepTarget::Kind::kExplore;
    return {Product::ReachGoal{a, b, explore ? SearchMode::kAny : SearchMode::kNone,
                               explore ? s.target.prop : -1},
            accept_for(s.target)};
  }

  /// Geodesic cost (in the product) of the current plan up to its next accepting visit.
  double plan_cost_to_acceptance() {
    double cost = 0;
    Product::Start st = start_here({q});
    bool first = true;
    for (const PlanStep& s : plan) {
      for (std::size_t k = first ? edge_k : 0; k < s.edges.size(); ++k) {
        auto [a, b] = s.edges[k];
        if (st.states.front() != a) return kInf;
        auto [g, accept] = goal_of(s, k);
        std::optional<ProductPath> r = product.reach(st, g, accept, fixed_blocked());
        if (!r) return kInf;
        cost += r->cost;
        const ProductNode& end = r->nodes.back();
        st = Product::Start{{b}, grid.centre(end.cell),
                            field.label_of_cell(end.cell).may};
      }
      first = false;
      if (mission.accepting(s.to)) return cost;
    }
    return kInf;
  }

  /// Beyond the paper: after a rebinding, take a cheaper NBA path if there is one.
  void maybe_reroute(const std::string& why) {
    if (!ex.opt_.reroute || plan.empty()) return;
    std::optional<ProductPath> r = best_route({q});
    if (!r) return;
    double old_cost = plan_cost_to_acceptance();
    if (!(r->cost < old_cost * 0.95 - 0.3)) return;
    // Not back to a target people stand in the way of for now.
    std::vector<PlanStep> steps = to_steps(*r);
    for (const PlanStep& st : steps)
      if (is_deferred(st.target)) return;
    // Replace the steps up to the next accepting visit.
    while (!plan.empty()) {
      bool acc = mission.accepting(plan.front().to);
      plan.pop_front();
      if (acc) break;
    }
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) plan.push_front(*it);
    edge_k = 0;
    json order = json::array();
    for (const PlanStep& s : steps) order.push_back(target_json(s.target));
    emit("reroute", {{"reason", why},
                     {"old_cost", std::isinf(old_cost) ? json(nullptr) : json(round3(old_cost))},
                     {"new_cost", round3(r->cost)},
                     {"order", order}});
    ++out.rebinds;
    start_step();
  }

  // ------------------------------------------------------------ the NBA
  void fire(State to, bool planned) {
    json j = {{"from", q},
              {"to", to},
              {"label", mission.letter_to_string(*letter)},
              {"at", xy(pos())},
              {"planned", planned}};
    if (to != q) refusals.clear();
    q = to;
    blocked_events = 0;
    people_waits = 0;
    ++out.transitions;
    if (mission.accepting(q)) j["accepting"] = true;
    emit("transition", j);
  }

  /// The accepting visits of the committed run: the prefix ends at the
  /// first, each later one completes a cycle.
  void count_visits() {
    int v = runs.visits(q);
    if (v < visits_seen) {  // a switch to a run with fewer visits
      visits_seen = v;
      out.cycles = std::max(0, v - 1);
    }
    while (visits_seen < v) {
      ++visits_seen;
      if (visits_seen == 1) {
        prefix_done = true;
      } else {
        ++out.cycles;
        emit("cycle", {{"cycles", out.cycles}});
      }
    }
    out.accepting_visits = v;
  }

  /// The run is over when it may stay where it is forever (an accepting
  /// state whose self-loop holds on the letter read last), or when the
  /// cycles asked for are done and the known world still has an accepting
  /// cycle to go on with.
  bool check_completed() {
    if (std::optional<State> h = runs.accepting_hold(*letter)) {
      switch_run(*h, "an accepting state whose self-loop holds here");
      finish(OutcomeKind::kCompleted,
             "accepting NBA state " + std::to_string(q) + " with its self-loop true on " +
                 mission.letter_to_string(*letter) + ": staying here satisfies the task");
      return true;
    }
    if (prefix_done && ex.opt_.cycles > 0 && out.cycles >= ex.opt_.cycles &&
        product.accepting_cycle_reachable(start_here(run_states()), SearchMode::kNone)) {
      finish(OutcomeKind::kCompleted,
             "the prefix and " + std::to_string(out.cycles) +
                 " cycle(s) of the suffix are done, and an accepting cycle remains reachable");
      return true;
    }
    return false;
  }

  void on_letter(Letter l, bool world_caused) {
    letter = l;
    emit("label",
         {{"label", mission.letter_to_string(l)}, {"bits", l}, {"at", xy(pos())}, {"q", q}});
    if (!runs.can_read(l)) {
      out.caused_by_world = world_caused;
      finish(OutcomeKind::kViolated,
             "the observed label " + mission.letter_to_string(l) +
                 " leaves no run of the NBA a transition: the task is violated (" +
                 (world_caused ? "the world changed around the robot" : "by the robot's motion") + ")");
      return;
    }
    runs.read(l);
    bool fired = false;
    if (!plan.empty() && edge_k < plan.front().edges.size()) {
      auto [a, b] = plan.front().edges[edge_k];
      if (a == q && mission.takes(a, b, l) && runs.contains(b)) {
        fire(b, true);
        ++edge_k;
        fired = true;
      }
    }
    bool replan = false;
    if (!fired && !(mission.takes(q, q, l) && runs.contains(q))) {
      // Not planned: another move of the committed run, else another run.
      std::optional<State> alt;
      for (const Edge& e : mission.out(q))
        if (e.dst != q && e.guard.holds(l) && (!alt || (product.live(e.dst) && !product.live(*alt))))
          alt = e.dst;
      if (alt) {
        fire(*alt, false);
      } else {
        std::optional<State> best;
        for (State r : runs.states())
          if (!best || (product.live(r) && !product.live(*best)) ||
              (product.live(r) == product.live(*best) && runs.visits(r) > runs.visits(*best)))
            best = r;
        switch_run(*best, "the committed run has no move on " + mission.letter_to_string(l));
      }
      replan = true;
    }
    count_visits();
    if (check_completed()) return;
    if (replan) {
      plan.clear();
      reroute_from_scratch("an unplanned transition");
      edge_k = 0;
      start_step();
      return;
    }
    // Step done?
    if (!plan.empty() && edge_k >= plan.front().edges.size() && q == plan.front().to) {
      PlanStep done = plan.front();
      plan.pop_front();
      edge_k = 0;
      emit("step_done", {{"subgoal", done.subgoal}, {"q", q}});
      if (plan.empty()) {
        refill();  // starts the next step itself
      } else if (!finished) {
        start_step();
      }
    }
  }

  // ------------------------------------------------------------ targets
  /// The current step's edge (q, next state), if the plan is in step with the run.
  std::optional<std::pair<State, State>> current_edge() const {
    if (plan.empty() || edge_k >= plan.front().edges.size()) return std::nullopt;
    auto e = plan.front().edges[edge_k];
    if (e.first != q) return std::nullopt;
    return e;
  }

  /// Whether `t` is an instance or a region search deferred for now.
  bool is_deferred(const StepTarget& t) const {
    std::string key;
    if (t.kind == StepTarget::Kind::kInstance) key = t.id;
    else if (t.kind == StepTarget::Kind::kExplore) key = "region " + t.region;
    else return false;
    auto it = deferred.find(key);
    return it != deferred.end() && it->second >= now();
  }

  /// Whether a search for `prop` at `cell` is in some region not deferred.
  bool searchable(int prop, int cell) const {
    if (deferred.empty()) return true;
    for (const world::Region* r : field.search_regions(prop, grid.centre(cell))) {
      auto it = deferred.find("region " + r->name);
      if (it == deferred.end() || it->second < now()) return true;
    }
    return false;
  }

  /// Whether the letter at `cell` is not only the doing of deferred
  /// instances (people stand in their way for now).
  bool usable(int cell) const {
    if (deferred.empty()) return true;
    const Point c = grid.centre(cell);
    const Letter may = field.label_of_cell(cell).may;
    for (Letter b = may; b; b &= b - 1) {
      const int i = __builtin_ctzll(b);
      if (mission.props()[static_cast<std::size_t>(i)].is_region) continue;
      for (const KnownInstance* k : field.providers(i, c)) {
        auto it = deferred.find(k->id);
        if (it == deferred.end() || it->second < now()) return true;
      }
      return false;
    }
    return true;
  }

  /// Gate (and exploration) rebinding: the next place where the step's
  /// letter can be read, N(x) in the product: the nearest known instance
  /// (or place) where the whole guard holds and the way there keeps the
  /// state, else the nearest unsearched place its binding allows. When none
  /// is left, another NBA path; false when nothing is left at all.
  bool choose_next(const std::string& rule, const std::string& reason) {
    std::optional<std::pair<State, State>> e = current_edge();
    if (!e) return reroute_from_scratch(rule + ": " + reason);
    PlanStep& s = plan.front();
    StepTarget old = s.target;
    Product::Start st = start_here({q});
    std::optional<ProductPath> r;
    for (bool resting : {true, false}) {
      if (!resting && resting_people.empty()) break;
      for (bool narrow : {false, true}) {
        for (SearchMode m : {SearchMode::kNone, SearchMode::kUnknown, SearchMode::kAny}) {
          r = product.reach(st, Product::ReachGoal{e->first, e->second, m, -1},
                            [&](int cell, int find) {
                              if (find >= 0) return m != SearchMode::kNone && searchable(find, cell);
                              return usable(cell);
                            },
                            fixed_blocked(narrow, resting));
          if (r) break;
        }
        if (r) break;
      }
      if (r) break;
    }
    if (!r) {
      bool ok = reroute_from_scratch(rule + ": " + reason + "; no place for this step is left");
      if (ok) {
        edge_k = 0;
        start_step();
      }
      return ok;
    }
    const ReadEvent& last = r->reads.back();
    s.target = target_at(r->nodes.back(), last.from, last.to, last.search_prop);
    ++out.rebinds;
    emit("rebind", {{"rule", rule},
                    {"reason", reason},
                    {"from", target_json(old)},
                    {"to", target_json(s.target)},
                    {"distance", round3(r->cost)}});
    reset_navigation();
    maybe_reroute("after " + rule + " rebinding");
    return true;
  }

  /// Greedy: a perceived valid instance closer than the current target where
  /// the step's letter can be read.
  void greedy() {
    if (!ex.opt_.greedy || plan.empty()) return;
    std::optional<std::pair<State, State>> e = current_edge();
    if (!e) return;
    PlanStep& s = plan.front();
    if (edge_k + 1 != s.edges.size()) return;  // the target is for the step's last edge
    int prop = s.target.prop;
    if (prop < 0 || mission.props()[static_cast<std::size_t>(prop)].is_region) return;
    if (field.version() == greedy_version && now() - greedy_time < 1.0) return;
    greedy_version = field.version();
    greedy_time = now();
    const bool exploring = s.target.kind == StepTarget::Kind::kExplore;
    double d_now = s.target.kind == StepTarget::Kind::kInstance ? world::distance(pos(), s.target.point)
                                                                : kInf;
    std::vector<std::pair<double, const KnownInstance*>> cands;
    for (const KnownInstance& k : ex.knowledge_.instances()) {
      if (k.missing || k.id == s.target.id || std::isinf(k.last_seen)) continue;
      if (!ex.knowledge_.valid_for(prop, k)) continue;
      double d = world::distance(pos(), k.position);
      if (d < d_now - (std::isinf(d_now) ? 0 : ex.opt_.greedy_margin)) cands.push_back({d, &k});
    }
    std::sort(cands.begin(), cands.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    if (cands.size() > 3) cands.resize(3);
    for (auto [d, k] : cands) {
      StepTarget t;
      t.kind = StepTarget::Kind::kInstance;
      t.prop = prop;
      t.id = k->id;
      t.point = t.fire = k->position;
      std::optional<ProductPath> r =
          product.reach(start_here({q}), Product::ReachGoal{e->first, e->second, SearchMode::kNone, -1},
                        accept_for(t), fixed_blocked());
      if (!r) continue;  // the whole guard cannot hold near it, or no way there keeps the state
      StepTarget old = s.target;
      t.fire = grid.centre(r->nodes.back().cell);
      s.target = t;
      ++out.rebinds;
      emit("rebind", {{"rule", exploring ? "greedy-explore" : "greedy"},
                      {"reason", exploring ? k->id + " seen while exploring " + old.region
                                           : k->id + " is closer than " + old.id},
                      {"from", target_json(old)},
                      {"to", target_json(s.target)},
                      {"d_old", std::isinf(d_now) ? json(nullptr) : json(round3(d_now))},
                      {"d_new", round3(d)}});
      reset_navigation();
      maybe_reroute("after greedy rebinding");
      return;
    }
  }

  /// How close the robot must come to an instance target.
  double stop_distance(const StepTarget& t) const {
    if (t.kind == StepTarget::Kind::kInstance) {
      const KnownInstance* k = ex.knowledge_.find(t.id);
      return 0.85 * (k ? k->radius : 1.0);
    }
    return 0.3;
  }

  /// The target of the current edge: the step's own for its last edge, a
  /// point (where the letter is read on the way) for earlier ones.
  StepTarget current_target() const {
    StepTarget t = plan.front().target;
    if (edge_k + 1 < plan.front().edges.size()) {
      t.kind = StepTarget::Kind::kPoint;
      t.id.clear();
    }
    return t;
  }

  /// Whether the robot is at target t: an instance within its stop
  /// distance or at the end of its path; a place where the step's letter is
  /// read where it stands (or the very end of its path); an exploration
  /// target at the end of its path.
  bool arrived(const StepTarget& t) const {
    if (std::isinf(nav_goal.x)) return false;
    const double d = world::distance(pos(), nav_goal);
    switch (t.kind) {
      case StepTarget::Kind::kInstance: {
        // At the end of its path, or where the step's letter is read (by the
        // believed instances) close enough to it or to the path's end.
        if (d <= 0.05) return true;
        if (d > 0.35 && world::distance(pos(), t.point) > stop_distance(t) + 0.15) return false;
        std::optional<std::pair<State, State>> e = current_edge();
        if (!e) return false;
        std::vector<State> nx = product.successors({e->first}, field.at(pos()).may);
        return std::binary_search(nx.begin(), nx.end(), e->second);
      }
      case StepTarget::Kind::kExplore:
        return viewpoint && world::distance(pos(), viewpoint->point) <= 0.35;
      default: {
        // Where the step's letter is read: the exact label where the robot stands.
        std::optional<std::pair<State, State>> e = current_edge();
        if (!e || d > 1.0) return false;
        const Letter here = field.at(pos()).may;
        if (letter && here == *letter) return d <= 0.05;  // not a new letter: at the very end
        std::vector<State> nx = product.successors({e->first}, here);
        return std::binary_search(nx.begin(), nx.end(), e->second) || d <= 0.05;
      }
    }
  }

  /// Geodesic distances (metres) from the robot over the cells it may be in
  /// while in state `from` (infinity elsewhere).
  std::vector<double> allowed_distances(State from) {
    const int n = grid.width() * grid.height();
    std::vector<double> d(static_cast<std::size_t>(n), kInf);
    std::optional<int> s0 = grid.nearest_free(pos(), 0.6);
    if (!s0) return d;
    const int here = field.class_of(*s0);
    const std::vector<std::uint8_t>& fixed = *fixed_blocked();
    auto allowed = [&](int c) {
      if (fixed[static_cast<std::size_t>(c)]) return false;  // a fixed object seen there
      const int k = field.class_of(c);
      return k == here || product.travel(k, from);
    };
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    d[static_cast<std::size_t>(*s0)] = 0;
    open.push({0.0, *s0});
    const int w = grid.width(), h = grid.height();
    while (!open.empty()) {
      auto [dc, c] = open.top();
      open.pop();
      if (dc > d[static_cast<std::size_t>(c)]) continue;
      const int ci = c % w, cj = c / w;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if (!di && !dj) continue;
          const int i = ci + di, j = cj + dj;
          if (i < 0 || j < 0 || i >= w || j >= h) continue;
          const int nb = j * w + i;
          if (!grid.free(nb) || !allowed(nb)) continue;
          if (di && dj && (!grid.free(cj * w + i) || !grid.free(j * w + ci))) continue;
          const double nd = dc + (di && dj ? M_SQRT2 : 1.0) * grid.resolution();
          if (nd < d[static_cast<std::size_t>(nb)]) {
            d[static_cast<std::size_t>(nb)] = nd;
            open.push({nd, nb});
          }
        }
    }
    return d;
  }

  /// The next viewpoint of the current search (the step's target region);
  /// false when the region is searched (or nothing more can be seen).
  bool choose_viewpoint() {
    const StepTarget t = current_target();
    if (t.kind != StepTarget::Kind::kExplore || t.region.empty()) return false;
    if (standing_for != q) {
      // Where the robot may stand while searching: places it may be in without leaving q.
      Standing st;
      const State from = q;
      st.allowed = [this, from](int c) { return product.travel(field.class_of(c), from); };
      for (const KnownInstance& k : ex.knowledge_.instances())
        if (!k.missing && (k.prior || !std::isinf(k.last_seen)) &&
            (!is_person(k.object_class) || (!k.moving && k.last_seen >= now() - 10.0)))
          st.blockers.push_back({k.position, is_person(k.object_class) ? 0.25 : 0.2});
      coverage.set_standing(std::move(st));
      standing_for = q;
    }
    const bool second = std::find(thorough.begin(), thorough.end(), t.region) != thorough.end();
    coverage.set_target_fraction(second ? 1.0 : ex.opt_.search_coverage);
    viewpoint = coverage.next_viewpoint(t.region, allowed_distances(q));
    path.clear();
    nav_goal = {kInf, kInf};
    return viewpoint.has_value();
  }

  /// The search of `region` is over: searched, and the next place for the step.
  void finish_search(const std::string& region) {
    RegionCoverage c = coverage.coverage(region);
    if (std::find(thorough.begin(), thorough.end(), region) != thorough.end())
      ex.knowledge_.mark_exhausted(region);
    else
      ex.knowledge_.mark_searched(region);
    emit("searched", {{"region", region},
                      {"coverage", round3(c.fraction)},
                      {"observable_m2", round3(c.observable_cells * c.cell_area)},
                      {"viewpoints", viewpoints_done}});
    viewpoints_done = 0;
    futile_turns = 0;
    sync_field();
    std::ostringstream why;
    why << "nothing valid seen in " << region << " (" << std::lround(100 * c.fraction) << " % of its floor seen)";
    choose_next("explore", why.str());
  }

  /// Gate and exploration bookkeeping at the target.
  void at_target() {
    PlanStep& s = plan.front();
    if (s.target.kind == StepTarget::Kind::kInstance)
      if (KnownInstance* k = ex.knowledge_.find(s.target.id)) s.target.point = k->position;  // follow moving instances
    const StepTarget t = current_target();
    if (t.kind == StepTarget::Kind::kInstance) {
      KnownInstance* k = ex.knowledge_.find(t.id);
      if (!k || k->missing) {
        emit("declined", {{"from", q},
                          {"guard_of", step_json(s)},
                          {"label", mission.letter_to_string(letter.value_or(0))},
                          {"reason", t.id + " was found missing"}});
        choose_next("gate", t.id + " is not where it was believed to be");
        return;
      }
    }
    if (t.kind == StepTarget::Kind::kExplore && !t.region.empty()) {
      if (!viewpoint && !choose_viewpoint()) {
        finish_search(t.region);
        return;
      }
      // Seen on the way: a viewpoint that would add nothing is given up.
      if (spin_start < 0 && coverage.new_area(t.region, viewpoint->cell) < coverage.params().min_new_area) {
        coverage.mark_visited(t.region, viewpoint->cell);
        viewpoint.reset();
        path.clear();
        if (!choose_viewpoint()) finish_search(t.region);
        return;
      }
    }
    if (!arrived(t) || now() < recover_until) {
      arrived_at = -1;
      return;
    }
    if (arrived_at < 0) arrived_at = now();
    if (t.kind == StepTarget::Kind::kExplore) {
      if (spin_start < 0) {
        spin_start = now();
        ++viewpoints_done;
        seen_before_turn = coverage.fraction_seen(t.region);
        emit("explore", {{"region", t.region},
                         {"at", xy(pos())},
                         {"viewpoint", viewpoints_done},
                         {"seen", round3(coverage.fraction_seen(t.region))}});
      }
      if (now() - spin_start > 2 * M_PI / (0.8 * ex.opt_.max_yaw_rate) + 0.5) {
        coverage.mark_visited(t.region, viewpoint->cell);
        viewpoint.reset();
        spin_start = -1;
        arrived_at = -1;
        path.clear();
        // Look-arounds that show (almost) nothing new although the model said
        // they would: the model misses an occluder; three in a row end the search.
        futile_turns = coverage.fraction_seen(t.region) - seen_before_turn < 0.005 ? futile_turns + 1 : 0;
        if (futile_turns >= 3 || !choose_viewpoint()) finish_search(t.region);
      }
      return;
    }
    if (now() - arrived_at > ex.opt_.look_time) {
      // The gate: at the target, yet the guard's label was not observed.
      emit("declined", {{"from", q},
                        {"guard_of", step_json(s)},
                        {"label", mission.letter_to_string(letter.value_or(0))},
                        {"reason", t.kind == StepTarget::Kind::kInstance
                                       ? t.id + " not observed within its radius"
                                       : "the planned label was not observed"}});
      if (t.kind == StepTarget::Kind::kInstance) {
        KnownInstance* k = ex.knowledge_.find(t.id);
        if (k) {
          ++refusals[k->id];
          if (!ex.knowledge_.observed(*k, now()) || refusals[k->id] >= kMaxRefusals) {
            k->missing = true;
            k->missing_since = now();
            emit("world", {{"change", "missing"},
                           {"id", k->id},
                           {"class", k->object_class},
                           {"at", xy(k->position)},
                           {"source", "gate"}});
            sync_field();
          }
        }
        choose_next("gate", t.id + " is not there");
      } else {
        reroute_from_scratch("the planned label was not observed at the target");
        edge_k = 0;
        start_step();
      }
    }
  }

  // ------------------------------------------------------------ motion
  /// Obstacles for the local planner in three levels, around each object's
  /// body (as perception saw it: KnownInstance::body; a person's kPersonRadius,
  /// another object's 0.2 m until seen). `obstacles`: the objects seen in the
  /// last seconds (people where they are now), the map's fixed objects not
  /// found missing, and where fixed objects were seen lately (even when found
  /// missing at their believed place: perception saw their surface there),
  /// 0.25 m or more from the footprint. `tight_obstacles`: 5 cm (narrow
  /// corridors, when the comfortable margin closes every way).
  /// `still_obstacles`: what does not move out of the way now — fixed objects
  /// perception has seen and people standing still — 2 cm; walking people are
  /// left out (waiting for them is a way; a can in a doorway, or a person who
  /// stays there, is not). `fixed_obstacles`: the fixed objects alone, what
  /// routes, targets and the verdict `infeasible` count with (people move).
  void update_obstacles() {
    obstacles.clear();
    tight_obstacles.clear();
    fixed_obstacles.clear();
    still_obstacles.clear();
    resting_people.clear();
    const double fp = mission.world().footprint_radius();
    for (const KnownInstance& k : ex.knowledge_.instances()) {
      const bool person = is_person(k.object_class);
      const bool seen = !std::isinf(k.last_seen);
      const double body = person ? kPersonRadius : seen ? k.body : 0.2;
      // A person is kept where last seen: a few seconds if walking, longer if
      // resting (the camera loses people beside the robot while it turns).
      double keep = !person ? 30.0 : k.moving ? 1.5 : 10.0;
      bool recent = k.last_seen >= now() - keep;
      bool fixed_prior = k.prior && !person;
      if (!k.missing && (recent || fixed_prior)) {
        obstacles.push_back({k.position, fp + std::max(0.25, body + 0.1)});
        tight_obstacles.push_back({k.position, fp + body + 0.05});
        if (!person && seen) still_obstacles.push_back({k.position, fp + body + 0.02});
        // A person standing still (a resting patient) does not step aside.
        if (person && !k.moving && recent) {
          still_obstacles.push_back({k.position, fp + body + 0.05});
          auto it = still_since.find(k.id);
          if (it != still_since.end() && it->second > 0 && now() - it->second >= kRestingAfter)
            resting_people.push_back({k.position, fp + body + 0.05});
        }
        if (!person && seen) fixed_obstacles.push_back({k.position, fp + body + 0.02});
      }
      // Where it was seen, when that differs (a fixed object off its map
      // position): a point of its visible surface, so the footprint and a
      // margin keep the robot off it.
      if (!std::isnan(k.seen_at.x) && (world::distance(k.seen_at, k.position) > 0.05 || k.missing) &&
          (!k.missing || (!person && recent))) {
        obstacles.push_back({k.seen_at, fp + 0.1});
        tight_obstacles.push_back({k.seen_at, fp + 0.05});
        if (!person) {
          fixed_obstacles.push_back({k.seen_at, fp + 0.02});
          still_obstacles.push_back({k.seen_at, fp + 0.02});
        }
      }
    }
  }

  /// The cells routes and targets keep out of: where the fixed objects
  /// perception has seen are (not people: they move), and the grid's margin
  /// along walls unless `narrow` (recomputed when the obstacles change).
  /// With `resting`, also the people who have stood still for a while (a
  /// resting patient does not step aside): routes prefer ways around them,
  /// and fall back to ways through them (waiting) only when there is none.
  const std::vector<std::uint8_t>* fixed_blocked(bool narrow = false, bool resting = false) {
    auto same = [](const std::vector<DiscObstacle>& a, const std::vector<DiscObstacle>& b) {
      return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const DiscObstacle& x, const DiscObstacle& y) {
        return x.centre.x == y.centre.x && x.centre.y == y.centre.y && x.radius == y.radius;
      });
    };
    // update_obstacles() runs every control step; the masks only change with what it finds.
    if (!masks_valid || !same(masked_fixed, fixed_obstacles) || !same(masked_resting, resting_people)) {
      fixed_exact_mask = obstacle_mask(fixed_obstacles, /*with_margin=*/false);
      fixed_mask = fixed_exact_mask;
      for (std::size_t c = 0; c < fixed_mask.size(); ++c) fixed_mask[c] |= margin_mask[c];
      resting_exact_mask = fixed_exact_mask;
      if (!resting_people.empty()) {
        std::vector<std::uint8_t> rp = obstacle_mask(resting_people, /*with_margin=*/false);
        for (std::size_t c = 0; c < rp.size(); ++c) resting_exact_mask[c] |= rp[c];
      }
      resting_mask = resting_exact_mask;
      for (std::size_t c = 0; c < resting_mask.size(); ++c) resting_mask[c] |= margin_mask[c];
      masked_fixed = fixed_obstacles;
      masked_resting = resting_people;
      masks_valid = true;
    }
    if (resting && !resting_people.empty()) return narrow ? &resting_exact_mask : &resting_mask;
    return narrow ? &fixed_exact_mask : &fixed_mask;
  }

  /// The obstacles of planning level `level` (0: comfortable, 1: tight, 2: what does not move;
  /// plan_path's level 3 is level 2 without the grid's margin along walls).
  const std::vector<DiscObstacle>& obstacles_at(int level) const {
    return level == 0 ? obstacles : level == 1 ? tight_obstacles : still_obstacles;
  }

  /// One byte per grid cell: inside an obstacle disc, or (`with_margin`)
  /// within the grid's margin along walls.
  std::vector<std::uint8_t> obstacle_mask(const std::vector<DiscObstacle>& obs,
                                          bool with_margin = true) const {
    std::vector<std::uint8_t> m =
        with_margin ? margin_mask : std::vector<std::uint8_t>(margin_mask.size(), 0);
    for (const DiscObstacle& d : obs) {
      int c0 = grid.cell_of({d.centre.x - d.radius, d.centre.y - d.radius});
      int c1 = grid.cell_of({d.centre.x + d.radius, d.centre.y + d.radius});
      for (int j = c0 / grid.width(); j <= c1 / grid.width(); ++j)
        for (int i = c0 % grid.width(); i <= c1 % grid.width(); ++i) {
          int c = j * grid.width() + i;
          if (world::distance(grid.centre(c), d.centre) < d.radius) m[static_cast<std::size_t>(c)] = 1;
        }
    }
    return m;
  }

  /// Closes the cells within the backend's tracking margin of a cell the
  /// robot may not enter in state `from` (so the shield need not stop it
  /// at every boundary it passes), except cells where the goal is read.
  void add_clearance(std::vector<std::uint8_t>& m, State from,
                     const std::function<bool(int, int)>& accept, State to) const {
    const int r = static_cast<int>(std::ceil(envelope.margin / grid.resolution() - 1e-9));
    if (r <= 0) return;
    const int w = grid.width(), h = grid.height();
    std::vector<std::uint8_t> bad(static_cast<std::size_t>(w * h), 0);
    for (int c = 0; c < w * h; ++c) {
      if (!grid.free(c)) continue;
      const int k = field.class_of(c);
      if (product.travel(k, from)) continue;
      const std::vector<State>& nx = product.next(k, from);
      if (product.safe(k, from) && std::binary_search(nx.begin(), nx.end(), to) && accept(c, -1)) continue;
      bad[static_cast<std::size_t>(c)] = 1;
    }
    for (int c = 0; c < w * h; ++c) {
      if (!bad[static_cast<std::size_t>(c)]) continue;
      int ci = c % w, cj = c / w;
      for (int j = std::max(0, cj - r); j <= std::min(h - 1, cj + r); ++j)
        for (int i = std::max(0, ci - r); i <= std::min(w - 1, ci + r); ++i) {
          int n = j * w + i;
          if (bad[static_cast<std::size_t>(n)]) continue;
          if ((i - ci) * (i - ci) + (j - cj) * (j - cj) <= r * r) m[static_cast<std::size_t>(n)] = 1;
        }
    }
  }

  /// Whether the straight move a→b (after reading `before` last) keeps the
  /// state `from` until, at most in its final piece, the goal letter of
  /// `from`→`to` (when `final`).
  bool segment_ok(Point a, Point b, Letter before, State from, State to, bool final,
                  const std::vector<DiscObstacle>& obs, bool narrow = false) const {
    if (!grid.line_free(a, b, obs, narrow)) return false;
    std::vector<LabelField::Piece> ps = field.pieces(a, b);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const PlaceLabel& l = ps[i].label;
      if (l.may == before) continue;
      if (product.label_travel(l, from)) {
        before = l.may;
        continue;
      }
      if (final && i + 1 == ps.size() && product.label_safe(l, from)) {
        std::vector<State> nx = product.successors({from}, l.may);
        if (std::binary_search(nx.begin(), nx.end(), to)) return true;
      }
      return false;
    }
    return true;
  }

  /// The cells from `from` (exclusive) to the nearest pure cell (LabelField::pure)
  /// with the same expected letter, through such cells (at most 1 m); empty
  /// when `from` is pure or none is near.
  std::vector<int> to_pure_cell(int from, const std::vector<std::uint8_t>& blocked) const {
    if (field.pure(from)) return {};
    const Letter l = field.label_of_cell(from).may;
    const int w = grid.width(), h = grid.height();
    std::map<int, int> parent{{from, -1}};
    std::deque<std::pair<int, int>> open{{from, 0}};
    while (!open.empty()) {
      auto [c, depth] = open.front();
      open.pop_front();
      if (c != from && field.pure(c)) {
        std::vector<int> out;
        for (int v = c; v != from; v = parent[v]) out.push_back(v);
        std::reverse(out.begin(), out.end());
        return out;
      }
      if (depth >= 10) continue;
      const int ci = c % w, cj = c / w;
      for (int k = 0; k < 4; ++k) {
        const int i = ci + (k == 0) - (k == 1), j = cj + (k == 2) - (k == 3);
        if (i < 0 || j < 0 || i >= w || j >= h) continue;
        const int nb = j * w + i;
        if (!grid.free_exact(nb) || blocked[static_cast<std::size_t>(nb)] || parent.count(nb)) continue;
        if (field.label_of_cell(nb).may != l) continue;
        parent[nb] = c;
        open.push_back({nb, depth + 1});
      }
    }
    return {};
  }

  /// Plans the path of the current step in the product: from the robot,
  /// keeping the state, to the nearest place where the step's letter is
  /// read near its target. False when there is none (with the people seen
  /// lately as obstacles when `with_people`).
  bool plan_path(int level) {
    const std::vector<DiscObstacle>& obs = obstacles_at(std::min(level, 2));
    const bool narrow = level >= 3;  // the footprint alone, no margin along walls
    std::optional<std::pair<State, State>> e = current_edge();
    if (!e) return false;
    const bool last_edge = edge_k + 1 == plan.front().edges.size();
    StepTarget t = plan.front().target;
    if (!last_edge) t.kind = StepTarget::Kind::kPoint;  // read on the way
    auto [g, accept] = goal_of(plan.front(), edge_k);
    std::vector<std::uint8_t> blocked = obstacle_mask(obs, !narrow);
    std::vector<std::uint8_t> clear = blocked;
    add_clearance(clear, e->first, accept, e->second);
    std::optional<ProductPath> r;
    const bool to_viewpoint = t.kind == StepTarget::Kind::kExplore && viewpoint.has_value();
    if (to_viewpoint) {
      const int goal_cell = viewpoint->cell;
      auto at_goal = [goal_cell](int c) { return c == goal_cell; };
      r = product.travel(start_here({q}), q, at_goal, &clear);
      if (!r) r = product.travel(start_here({q}), q, at_goal, &blocked);
    } else {
      r = product.reach(start_here({q}), g, accept, &clear);
      if (!r) r = product.reach(start_here({q}), g, accept, &blocked);
    }
    if (!r) return false;
    // Waypoints: the robot, then the cells' centres, shortened where the
    // straight line keeps the same letters allowed.
    std::vector<Point> pts{pos()};
    for (std::size_t i = 1; i < r->nodes.size(); ++i) pts.push_back(grid.centre(r->nodes[i].cell));
    // For an instance, go on toward it while the letter stays the goal's:
    // the free place nearest to it within the stop distance.
    nav_goal_deep = false;
    if (t.kind == StepTarget::Kind::kInstance) {
      if (const KnownInstance* k = ex.knowledge_.find(t.id)) {
        const Point end = pts.back();
        const double reach = stop_distance(t);
        std::vector<std::pair<double, int>> cells;
        int c0 = grid.cell_of({k->position.x - reach, k->position.y - reach});
        int c1 = grid.cell_of({k->position.x + reach, k->position.y + reach});
        for (int j = c0 / grid.width(); j <= c1 / grid.width(); ++j)
          for (int i = c0 % grid.width(); i <= c1 % grid.width(); ++i) {
            int c = j * grid.width() + i;
            double dd = world::distance(grid.centre(c), k->position);
            if (dd <= reach && grid.free(c)) cells.push_back({dd, c});
          }
        std::sort(cells.begin(), cells.end());
        for (auto [dd, c] : cells) {
          Point deeper = grid.centre(c);
          if (world::distance(deeper, end) < 0.05) break;  // the end is already as deep as it gets
          bool clear = true;
          for (const DiscObstacle& o : obs)
            if (world::distance(deeper, o.centre) < o.radius) clear = false;
          if (!clear) continue;
          std::vector<State> nx = product.successors({e->first}, field.at(deeper).may);
          if (!std::binary_search(nx.begin(), nx.end(), e->second)) continue;
          if (!grid.line_free(end, deeper, obs)) continue;
          pts.push_back(deeper);
          nav_goal_deep = true;
          break;
        }
      }
    }
    // The letter is first read in a cell an edge may cross: go on, while
    // the letter stays the same, to the nearest cell it holds all over.
    if (!to_viewpoint) {
      std::vector<int> more = to_pure_cell(r->nodes.back().cell, blocked);
      for (int c : more) pts.push_back(grid.centre(c));
    }
    // pts index of the first goal cell (none on the way to a viewpoint)
    const std::size_t goal_index = to_viewpoint ? pts.size() + 1 : r->nodes.size() - 1;
    std::vector<Point> out{pts.front()};
    Letter before = letter.value_or(0);
    std::size_t i = 0;
    while (i + 1 < pts.size()) {
      std::size_t j = i + 1;
      while (j + 1 < pts.size() &&
             segment_ok(pts[i], pts[j + 1], before, e->first, e->second, j + 1 >= goal_index, obs, narrow))
        ++j;
      out.push_back(pts[j]);
      if (j < goal_index) before = field.at(pts[j]).may;
      i = j;
    }
    path = std::move(out);
    nav_goal = path.back();
    nav_cost = r->cost;
    path_version = field.version();
    return true;
  }

  backends::VelocityCommand navigate() {
    backends::VelocityCommand cmd;
    if (plan.empty()) return cmd;
    update_obstacles();
    // Recovery: after touching something, back off a little, then re-plan.
    if (now() < recover_until) {
      // Away from the nearest obstacle disc (or toward free space), in the
      // robot's frame: the A1 may step sideways and back.
      world::Pose2 pose = ex.backend_.pose();
      Point x = pose.position(), away{-std::cos(pose.yaw), -std::sin(pose.yaw)};
      double best = 1.2;
      for (const DiscObstacle& d : obstacles) {
        double dd = world::distance(x, d.centre);
        if (dd < best && dd > 1e-6) best = dd, away = (1.0 / dd) * (x - d.centre);
      }
      if (best >= 1.2)
        if (std::optional<int> c = grid.nearest_free(x, 1.0, obstacles)) {
          Point f = grid.centre(*c) - x;
          if (world::norm(f) > 1e-6) away = (1.0 / world::norm(f)) * f;
        }
      // Repeated contacts at one place: turn the escape direction by 90° each time.
      double turn = M_PI / 2 * (contacts_here % 4);
      away = {std::cos(turn) * away.x - std::sin(turn) * away.y,
              std::sin(turn) * away.x + std::cos(turn) * away.y};
      double c = std::cos(pose.yaw), sn = std::sin(pose.yaw);
      cmd.vx = 0.25 * (c * away.x + sn * away.y);
      cmd.vy = 0.25 * (-sn * away.x + c * away.y);
      return cmd;
    }
    const StepTarget t = current_target();
    world::Pose2 pose = ex.backend_.pose();
    Point x = pose.position();
    auto face = [&](double yaw) {
      double e = wrap_angle(yaw - pose.yaw);
      cmd.yaw_rate = std::clamp(2.0 * e, -ex.opt_.max_yaw_rate, ex.opt_.max_yaw_rate);
    };
    if (arrived(t)) {
      if (t.kind == StepTarget::Kind::kExplore && spin_start >= 0) {
        cmd.yaw_rate = 0.8 * ex.opt_.max_yaw_rate;
      } else {
        // Face the object where it was last seen (a map instance keeps the map's position,
        // and the object may stand beside it), else the target point.
        Point look = t.point;
        if (t.kind == StepTarget::Kind::kInstance)
          if (const KnownInstance* k = ex.knowledge_.find(t.id); k && !std::isnan(k->seen_at.x))
            look = k->seen_at;
        if (world::distance(look, x) > 1e-3) face(std::atan2(look.y - x.y, look.x - x.x));
      }
      best_goal_dist = kInf;
      last_progress = now();
      return cmd;
    }
    // (Re)plan the path.
    if (path.empty() || now() - last_plan > 1.0 || path_version != field.version()) {
      last_plan = now();
      if (plan_path(0) || plan_path(1) || plan_path(2) || plan_path(3)) {
        no_path_since = -1;
      } else {
        path.clear();
        nav_goal = {kInf, kInf};
        if (no_path_since < 0) no_path_since = now();
      }
    }
    if (path.size() < 2) return cmd;
    // Pure pursuit on the path.
    Point look = path.back();
    double acc = 0;
    for (std::size_t i = 1; i < path.size(); ++i) {
      Point a = i == 1 ? x : path[i - 1];
      double seg = world::distance(a, path[i]);
      if (acc + seg >= kLookahead) {
        look = world::lerp(a, path[i], (kLookahead - acc) / std::max(seg, 1e-9));
        break;
      }
      acc += seg;
    }
    // Drop waypoints already passed.
    while (path.size() > 2 && world::distance(x, path[1]) < 0.3) path.erase(path.begin() + 1);
    double d = world::distance(x, path.back());
    double e = wrap_angle(std::atan2(look.y - x.y, look.x - x.x) - pose.yaw);
    cmd.yaw_rate = std::clamp(2.0 * e, -ex.opt_.max_yaw_rate, ex.opt_.max_yaw_rate);
    double v = ex.opt_.max_speed * std::max(0.0, std::cos(e));
    if (std::abs(e) > 0.9) v = 0;
    v = std::min(v, 0.5 + 0.6 * d);  // slow down near the goal
    cmd.vx = std::max(0.0, v);
    // Progress watch, on the length of the path still to go (a route may lead away from its
    // target for a while, e.g. along a corridor to the stairs).
    double remaining = path.size() > 1 ? world::distance(x, path[1]) : d;
    for (std::size_t i = 2; i < path.size(); ++i)
      remaining += world::distance(path[i - 1], path[i]);
    if (remaining < best_goal_dist - 0.2) best_goal_dist = remaining, last_progress = now(), shield_since_progress = 0;
    return cmd;
  }

  /// The shield: refuses (stops the translation of) a command that could
  /// make the robot read a letter no live run can take before it could stop.
  backends::VelocityCommand shield(backends::VelocityCommand cmd) {
    if (!ex.opt_.shield || !letter) return cmd;
    world::Pose2 pose = ex.backend_.pose();
    double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    double vx = cmd.vx, vy = cmd.vy;
    double sp = std::hypot(vx, vy);
    if (sp > envelope.max_speed && sp > 0) vx *= envelope.max_speed / sp, vy *= envelope.max_speed / sp;
    Point v{c * vx - s * vy, s * vx + c * vy};
    std::vector<State> states = runs.states();
    const double dt = ex.opt_.dt;
    std::optional<ShieldHit> hit =
        shield_check(product, field, states, *letter, pose.position(), v, dt, envelope);
    if (hit && envelope.margin > 0) {
      // Already within the margin of such a place: judge the centre line only,
      // so the robot can move away.
      backends::MotionEnvelope still = envelope;
      if (shield_check(product, field, states, *letter, pose.position(), {0, 0}, dt, envelope)) {
        still.margin = 0;
        hit = shield_check(product, field, states, *letter, pose.position(), v, dt, still);
      }
    }
    if (!hit) return cmd;
    ++out.shield_interventions;
    ++shield_since_progress;
    if (now() - last_shield_event > 1.0) {
      last_shield_event = now();
      emit("shield", {{"at", xy(pose.position())},
                      {"letter", mission.letter_to_string(hit->letter)},
                      {"where", xy(hit->where)},
                      {"command", json::array({round3(cmd.vx), round3(cmd.vy), round3(cmd.yaw_rate)})},
                      {"action", "stop and re-plan"}});
    }
    path.clear();  // re-plan at the next step
    cmd.vx = cmd.vy = 0;
    return cmd;
  }

  /// What the gait selector needs: stairs ahead, the people seen lately.
  control::SceneObservation scene() {
    control::SceneObservation obs;
    world::Pose2 pose = ex.backend_.pose();
    for (double ahead = 0; ahead <= 2.0 + 1e-9; ahead += 0.1) {
      Point p{pose.x + ahead * std::cos(pose.yaw), pose.y + ahead * std::sin(pose.yaw)};
      if (const world::TerrainArea* a = mission.world().terrain_at(p)) {
        obs.stairs_ahead = ahead;
        obs.stairs_name = a->name;
        break;
      }
    }
    for (const KnownInstance& k : ex.knowledge_.instances()) {
      if (!is_person(k.object_class) || k.missing || k.last_seen < now() - 2.0) continue;
      double& since = still_since[k.id];
      if (k.moving || since == 0) since = now();
      obs.people.push_back({world::distance(k.position, pose.position()), k.moving, now() - since});
    }
    return obs;
  }

  /// The robot could not make progress: people in the way mean waiting and
  /// trying again; a target no way reaches means another one.
  bool on_blocked() {
    const StepTarget& tg = plan.front().target;
    std::optional<std::pair<State, State>> e = current_edge();
    bool static_way = false, resting_way = false;
    if (e) {
      // A way past the fixed objects seen and the people resting (others
      // move); else one past the fixed objects alone.
      update_obstacles();
      auto [g, accept] = goal_of(plan.front(), edge_k);
      static_way = product.reach(start_here({q}), g, accept, fixed_blocked(true, true)).has_value();
      resting_way = !static_way && !resting_people.empty() &&
                    product.reach(start_here({q}), g, accept, fixed_blocked(true)).has_value();
    }
    // The shield refused most commands of the window: the way passes within
    // the tracking margin of a letter the task forbids.
    const bool shield_held = shield_since_progress > 0.5 * 25.0 / ex.opt_.dt;
    shield_since_progress = 0;
    emit("blocked", {{"target", target_json(tg)},
                     {"at", xy(pos())},
                     {"cause", shield_held   ? "the shield holds the robot"
                               : static_way  ? "people in the way"
                               : resting_way ? "people standing still in the way"
                                             : "no way to the target"}});
    // Waiting for people counts against the attempts only after many
    // waits (a visitor may stand in a doorway for a minute or two).
    const bool waiting = !shield_held && (static_way || resting_way) && ++people_waits <= kPeopleWaits;
    if (!waiting) ++blocked_events;
    if (blocked_events > 6) {
      finish(OutcomeKind::kStuck, "the robot cannot reach " + target_json(tg).dump() + " (" +
                                      std::to_string(blocked_events) + " attempts)");
      return false;
    }
    if (tg.kind == StepTarget::Kind::kExplore && static_way && !deferred.count("region " + tg.region)) {
      // People in the way of this search: another target first.
      deferred["region " + tg.region] = now() + 90.0;
      StepTarget before = tg;
      if (choose_next("gate", "people stand in the way of the search of " + tg.region + "; another target first") &&
          !(plan.front().target.kind == before.kind && plan.front().target.region == before.region))
        return true;
    }
    if (tg.kind == StepTarget::Kind::kExplore && viewpoint) {
      // Another viewpoint of the same search.
      coverage.mark_visited(tg.region, viewpoint->cell);
      reset_navigation();
      if (choose_viewpoint()) return true;
      finish_search(tg.region);
      return !finished;
    }
    if (static_way) {
      // People in the way: another target first (come back later), else
      // wait and try again (people move).
      if (tg.kind == StepTarget::Kind::kInstance && !deferred.count(tg.id)) {
        deferred[tg.id] = now() + 90.0;
        StepTarget before = tg;
        if (choose_next("gate", "people stand in the way of " + tg.id + "; another target first") &&
            !(plan.front().target.kind == before.kind && plan.front().target.id == before.id))
          return true;
      }
      reset_navigation();
      return true;
    }
    return choose_next("gate", "the target cannot be reached");
  }

  /// Perception: observations and world-model changes into the knowledge.
  void handle_frame(const perception::Frame& frame);

  /// Whether a class is one of perception's person classes.
  bool is_person(const std::string& cls) const { return perception.is_person(cls); }
};

void Executive::Impl::handle_frame(const perception::Frame& frame) {
  perception::PerceptionResult r = perception.process(frame);
  Knowledge& k = ex.knowledge_;
  // World-model changes: logged, and applied to the knowledge.
  for (const perception::WorldChange& c : r.changes) {
    Point at{c.position.x(), c.position.y()};
    emit("world", {{"change", perception::to_string(c.kind)},
                   {"id", c.id},
                   {"class", c.object_class},
                   {"at", xy(at)},
                   {"source", "perception"}});
  }
  // The knowledge follows the world model's beliefs.
  for (const perception::Instance& inst : perception.world().instances()) {
    KnownInstance* known = k.find(inst.info.id);
    Point at{inst.info.position.x(), inst.info.position.y()};
    if (!known) known = &k.add(inst.info.id, inst.info.object_class, at);
    known->position = at;
    if (inst.missing) {
      known->missing = true;
    } else if (known->missing && inst.last_seen > known->missing_since) {
      // Seen again after the gate gave it up (unless refused too often in this state).
      auto it = refusals.find(known->id);
      if (it == refusals.end() || it->second < kMaxRefusals) known->missing = false;
    }
    if (inst.last_seen >= 0) known->last_seen = inst.last_seen;
    known->moving = false;  // until an observation of this frame says otherwise
  }
  json objects = json::array();
  for (const perception::Observation& o : r.observations) {
    Point at{o.position.x(), o.position.y()};
    if (!o.instance_id.empty())
      if (KnownInstance* seen = k.find(o.instance_id)) {
        seen->seen_at = at;
        seen->moving = o.moving;
        if (seen->sightings.empty() || seen->sightings.back() != frame.time)
          seen->sightings.push_back(frame.time);
        // A person's body is the cylinder rule's; another object's the extent of its points
        // (half the larger horizontal side, capped: a cluster may take in some floor or wall).
        if (!o.person)
          seen->body = std::clamp(std::max({seen->body, 0.5 * o.size.x(), 0.5 * o.size.y()}), 0.03, 0.3);
        while (seen->sightings.size() > 1 && seen->sightings.front() < frame.time - 5.0)
          seen->sightings.erase(seen->sightings.begin());
      }
    objects.push_back({{"class", o.object_class},
                       {"id", o.instance_id},
                       {"track", o.track_id},
                       {"at", xy(at)},
                       {"moving", o.moving},
                       {"points", o.point_count}});
  }
  if (!objects.empty())
    emit("detections", {{"objects", objects}, {"latency_us", std::lround(r.timings.total_us)}});
  coverage.observe(frame);
  ++frames;
  perception_us += r.timings.total_us;
  sync_field();
}

Executive::Executive(const MissionModel& mission, backends::Backend& backend, EventLog& log,
                     RunOptions options)
    : mission_(mission), backend_(backend), log_(log), opt_(options), knowledge_(mission) {
  impl_ = std::make_unique<Impl>(*this);
}

Executive::~Executive() = default;

Outcome Executive::run() {
  Impl& m = *impl_;
  const bundle::Bundle& b = mission_.bundle();
  json props = json::array();
  for (const PropInfo& p : mission_.props()) props.push_back(p.name);
  m.emit("run_start", {{"format", kEventLogFormat},
                       {"version", kEventLogVersion},
                       {"backend", backend_.name()},
                       {"task", b.task},
                       {"spec", b.spec.path},
                       {"map", b.map.path},
                       {"map_sha256", b.map.sha256},
                       {"propositions", props},
                       {"nba_hoa", b.nba_hoa},
                       {"cycles", opt_.cycles},
                       {"time_limit", opt_.time_limit}});
  m.q = mission_.initial();
  m.sync_field();
  for (const PlanStep& s : m.bundle_steps(false)) m.plan.push_back(s);
  m.suffix_template = m.bundle_steps(true);
  if (m.plan.empty()) {
    for (const PlanStep& s : m.suffix_template) m.plan.push_back(s);
    m.prefix_done = true;
  }
  m.start_step();
  m.last_pos = m.prev_pos = m.pos();
  control::GaitKind gait = backend_.gait();
  m.emit("gait", {{"gait", control::to_string(gait)}, {"reason", "initial"}});

  while (!m.finished) {
    double t = m.now();
    if (t >= opt_.time_limit) {
      std::ostringstream limit;
      limit << opt_.time_limit;
      m.finish(OutcomeKind::kTimeout, "the time limit of " + limit.str() + " s passed with " +
                                          std::to_string(m.out.cycles) +
                                          " cycle(s) done, NBA state " + std::to_string(m.q));
      break;
    }
    if (std::optional<perception::Frame> f = backend_.capture()) m.handle_frame(*f);
    Point x = m.pos();
    if (t - m.last_pose_log >= opt_.pose_period) {
      world::Pose2 p = backend_.pose();
      m.emit("pose", {{"at", xy(x)},
                      {"yaw", round3(p.yaw)},
                      {"q", m.q},
                      {"gait", control::to_string(backend_.gait())}});
      m.last_pose_log = t;
    }
    // The observed label; a change is a new letter of the run's word. It is
    // the world's doing when the robot would read it where it was a step ago.
    Letter l = knowledge_.observed_label(x, t);
    if (!m.letter || l != *m.letter) {
      bool world_caused = m.letter && knowledge_.observed_label(m.prev_pos, t) == l;
      m.on_letter(l, world_caused);
    }
    m.prev_pos = x;
    if (m.finished) break;
    m.refill();
    if (m.plan.empty()) continue;
    m.greedy();
    if (m.finished || m.plan.empty()) continue;
    m.at_target();
    if (m.finished || m.plan.empty()) continue;
    backends::VelocityCommand cmd = m.navigate();
    // No progress toward the target for a long while, or no path.
    if ((m.no_path_since >= 0 && t - m.no_path_since > 8.0) || t - m.last_progress > 25.0) {
      if (!m.on_blocked()) break;
      continue;
    }
    cmd = m.shield(cmd);
    control::GaitDecision gd = m.gait_selector.update(m.scene(), t);
    if (gd.gait != gait) {
      backend_.request_gait(gd.gait);
      gait = gd.gait;
      m.emit("gait", {{"gait", control::to_string(gd.gait)}, {"reason", gd.reason}});
    }
    backend_.command(cmd);
    backends::StepStatus st = backend_.step(opt_.dt);
    if (st == backends::StepStatus::kBlocked) {
      if (m.blocked_since < 0) m.blocked_since = t;
      if (t - m.blocked_since > 0.4 && m.recover_until < t) {
        m.recover_until = t + 0.8;
        Point here = m.pos();
        m.contacts_here = world::distance(here, m.last_contact) < 0.3 ? m.contacts_here + 1 : 0;
        m.last_contact = here;
        m.path.clear();
        m.emit("contact", {{"at", xy(m.pos())}, {"action", "step away and re-plan"}});
      }
    } else {
      m.blocked_since = -1;
    }
    Point nx = m.pos();
    m.out.path_length += world::distance(m.last_pos, nx);
    m.last_pos = nx;
    if (st == backends::StepStatus::kFallen) {
      m.finish(OutcomeKind::kFallen, "the robot fell");
      break;
    }
  }
  Outcome o = *m.finished;
  o.path_length = m.out.path_length;
  o.frames = m.frames;
  o.perception_ms = m.frames ? m.perception_us / m.frames / 1000.0 : 0;
  o.shield_interventions = m.out.shield_interventions;
  json outcome = {{"outcome", to_string(o.kind)},
                  {"reason", o.reason},
                  {"time", round3(o.time)},
                  {"path_length", round3(o.path_length)},
                  {"accepting_visits", o.accepting_visits},
                  {"cycles", o.cycles},
                  {"transitions", o.transitions},
                  {"rebinds", o.rebinds},
                  {"final_state", o.final_state},
                  {"frames", o.frames},
                  {"perception_ms", round3(o.perception_ms)},
                  {"shield_interventions", o.shield_interventions}};
  if (o.kind == OutcomeKind::kViolated) outcome["cause"] = o.caused_by_world ? "world" : "motion";
  m.emit("outcome", outcome);
  return o;
}

}  // namespace vrpc::executive
