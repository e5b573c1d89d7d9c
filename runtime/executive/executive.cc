#include "runtime/executive/executive.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <sstream>

#include "runtime/control/gait_selector.h"
#include "runtime/executive/router.h"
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
        perception(config(), priors(mission, config())) {
    ex.knowledge_.person_classes = config().person_classes;
  }

  /// Perception's parameters for the executive: a person seen away from the
  /// known one is a new person unless the known one was found missing (so a
  /// second nurse in the corridor does not drag the map's nurse out of A).
  static perception::PerceptionConfig config() {
    perception::PerceptionConfig c;
    c.world.relocate_movables = false;
    return c;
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
  perception::Perception perception;

  // NBA and plan.
  State q = 0;
  std::optional<Letter> letter;
  std::deque<PlanStep> plan;
  std::vector<PlanStep> suffix_template;
  std::size_t edge_k = 0;  // edges of plan.front() fired so far
  bool prefix_done = false;
  Outcome out;
  std::optional<Outcome> finished;

  // Target bookkeeping for plan.front().
  double arrived_at = -1;  // time of arrival at the target, -1 when not there
  double spin_start = -1;  // exploration: time the look-around began
  /// An instance refused for the current step: where, when, and whether because it was not
  /// seen at its place (rather than because it could not be reached).
  struct Rejection {
    std::string id;
    Point at;
    double time = 0;
    bool unseen = true;
  };
  /// Instances refused for the current step. One that moves away from where it was refused is
  /// eligible again; so is one refused unseen and seen again since.
  std::vector<Rejection> rejected;
  /// Refusals of each instance since the NBA state last changed (they outlive re-routes, which
  /// start new steps): after kMaxRejections an instance stays refused until the next transition.
  std::map<std::string, int> refusals;
  static constexpr int kMaxRejections = 3;

  // Navigation.
  std::vector<Point> path;
  Point path_goal{kInf, kInf};
  double last_plan = -kInf;
  double best_goal_dist = kInf;
  double last_progress = 0;
  double no_path_since = -1;
  std::vector<DiscObstacle> obstacles;  // discs the robot's centre keeps out of (update_obstacles)
  double blocked_since = -1;            // the backend has reported kBlocked since then
  double recover_until = -1;            // backing off until then
  int contacts_here = 0;                // contacts in a row near the same place
  Point last_contact{kInf, kInf};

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
    if (t.prop >= 0) j["prop"] = mission.props()[t.prop].name;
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

  // ------------------------------------------------------------ the plan
  /// The steps of the bundle's subgoals.
  std::vector<PlanStep> bundle_steps(bool suffix) const {
    std::vector<PlanStep> steps;
    for (const bundle::Subgoal& sg : mission.bundle().subgoals) {
      if ((sg.phase == "suffix") != suffix) continue;
      PlanStep s;
      s.from = sg.from;
      s.to = sg.to;
      for (auto [a, b] : sg.edges) s.edges.push_back({a, b});
      s.suffix = suffix;
      s.subgoal = sg.index;
      s.target.point = {sg.locate.x, sg.locate.y};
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
        }
        // The positive proposition the target satisfies.
        for (std::size_t i = 0; i < mission.props().size(); ++i) {
          const PropInfo& p = mission.props()[i];
          bool match = t.kind == "region" ? p.is_region && p.region == t.name
                                          : !p.is_region && p.object_class == t.object_class;
          if (match && sg.guard.find(p.name) != std::string::npos &&
              sg.guard.find("!" + p.name) == std::string::npos) {
            s.target.prop = static_cast<int>(i);
            break;
          }
        }
        if (s.target.kind == StepTarget::Kind::kExplore && s.target.prop >= 0) {
          auto regions = ex.knowledge_.unsearched_regions_for(s.target.prop);
          for (const world::Region* r : regions)
            if (mission.world().in_region(*r, s.target.point)) s.target.region = r->name;
        }
        break;  // one target per step (the first positive proposition)
      }
      steps.push_back(s);
    }
    return steps;
  }

  void start_step() {
    arrived_at = -1;
    spin_start = -1;
    rejected.clear();
    path.clear();
    best_goal_dist = kInf;
    last_progress = now();
    no_path_since = -1;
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

  /// Labels between places: the regions at the robot, no objects.
  Letter travel_label() const { return ex.knowledge_.region_label(pos()); }

  std::vector<Place> current_places() const {
    std::vector<Place> places = places_from(mission, ex.knowledge_, grid, true);
    // Instances refused for the current step are not places for it.
    places.erase(std::remove_if(places.begin(), places.end(),
                                [&](const Place& p) {
                                  return !p.target.id.empty() && is_rejected(p.target.id);
                                }),
                 places.end());
    return places;
  }

  /// Whether instance `id` was refused for this step and has neither moved nor been seen since
  /// (or was refused kMaxRejections times).
  bool is_rejected(const std::string& id) const {
    if (auto it = refusals.find(id); it != refusals.end() && it->second >= kMaxRejections)
      return true;
    const KnownInstance* k = ex.knowledge_.find(id);
    for (const Rejection& r : rejected) {
      if (r.id != id) continue;
      if (!k) return true;
      const bool seen_since = r.unseen && !k->missing && k->last_seen > r.time;
      if (world::distance(k->position, r.at) < 0.5 && !seen_since) return true;
    }
    return false;
  }
  /// Refuses instance `id` for the current step; `unseen`: because it was not seen at its place.
  void reject(const std::string& id, bool unseen = true) {
    const KnownInstance* k = ex.knowledge_.find(id);
    rejected.push_back({id, k ? k->position : Point{kInf, kInf}, now(), unseen});
    ++refusals[id];
  }

  bool reroute_from_scratch(const std::string& why) {
    std::optional<Route> r =
        route_to_acceptance(mission, grid, q, pos(), current_places(), travel_label());
    if (!r) {
      finish(OutcomeKind::kInfeasible,
             "no accepting state is reachable from NBA state " + std::to_string(q) +
                 " through the known instances and the unsearched regions (" + why + ")");
      return false;
    }
    plan.clear();
    for (PlanStep& s : r->steps) s.suffix = prefix_done, plan.push_back(s);
    json order = json::array();
    for (const PlanStep& s : r->steps) order.push_back(target_json(s.target));
    emit("reroute", {{"reason", why}, {"new_cost", round3(r->cost)}, {"order", order}});
    return true;
  }

  /// Geodesic cost of the current plan up to its next accepting visit.
  double plan_cost_to_acceptance() const {
    double cost = 0;
    Point at = pos();
    for (const PlanStep& s : plan) {
      std::vector<double> field = grid.distance_field(at);
      cost += grid.distance_in(field, s.target.point);
      at = s.target.point;
      if (mission.accepting(s.to)) return cost;
    }
    return kInf;
  }

  /// Beyond the paper: after a rebinding, take a cheaper NBA path if there is one.
  void maybe_reroute(const std::string& why) {
    if (!ex.opt_.reroute || plan.empty()) return;
    std::optional<Route> r =
        route_to_acceptance(mission, grid, q, pos(), current_places(), travel_label());
    if (!r) return;
    double old_cost = plan_cost_to_acceptance();
    if (!(r->cost < old_cost * 0.95 - 0.3)) return;
    // Replace the steps up to the next accepting visit.
    while (!plan.empty()) {
      bool acc = mission.accepting(plan.front().to);
      plan.pop_front();
      if (acc) break;
    }
    for (auto it = r->steps.rbegin(); it != r->steps.rend(); ++it) {
      it->suffix = prefix_done;
      plan.push_front(*it);
    }
    edge_k = 0;
    json order = json::array();
    for (const PlanStep& s : r->steps) order.push_back(target_json(s.target));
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
    q = to;
    refusals.clear();
    ++out.transitions;
    if (mission.accepting(q)) {
      ++out.accepting_visits;
      j["accepting"] = true;
    }
    emit("transition", j);
  }

  void on_letter(Letter l) {
    letter = l;
    emit("label",
         {{"label", mission.letter_to_string(l)}, {"bits", l}, {"at", xy(pos())}, {"q", q}});
    bool fired = false;
    if (!plan.empty() && edge_k < plan.front().edges.size()) {
      auto [a, b] = plan.front().edges[edge_k];
      if (a == q && a != b && mission.takes(a, b, l)) {
        fire(b, true);
        ++edge_k;
        fired = true;
      }
    }
    if (!fired) {
      if (mission.takes(q, q, l)) {
        // stays in q
      } else {
        // Not planned: any other move the letter allows (then re-plan).
        std::optional<State> alt;
        for (const Edge& e : mission.out(q))
          if (e.dst != q && e.guard.holds(l)) {
            alt = e.dst;
            break;
          }
        if (!alt) {
          finish(OutcomeKind::kViolated, "the observed label " + mission.letter_to_string(l) +
                                             " leaves NBA state " + std::to_string(q) +
                                             " no transition: the task is violated");
          return;
        }
        fire(*alt, false);
        plan.clear();
        if (sink_reached()) return;
        reroute_from_scratch("an unplanned transition");
        edge_k = 0;
        start_step();
        return;
      }
    }
    if (sink_reached()) return;
    // Step done?
    if (!plan.empty() && edge_k >= plan.front().edges.size() && !plan.front().edges.empty() &&
        q == plan.front().to) {
      PlanStep done = plan.front();
      plan.pop_front();
      edge_k = 0;
      emit("step_done", {{"subgoal", done.subgoal}, {"q", q}});
      if (!done.suffix) {
        if (plan.empty() || plan.front().suffix) prefix_done = true;
      } else if (plan.empty() || !plan.front().suffix ||
                 (done.subgoal >= 0 && done.subgoal == suffix_template.back().subgoal)) {
        ++out.cycles;
        emit("cycle", {{"cycles", out.cycles}});
      }
      if (mission.accepting(q) && !prefix_done) prefix_done = true;
      if (prefix_done && ex.opt_.cycles > 0 && out.cycles >= ex.opt_.cycles) {
        finish(OutcomeKind::kCompleted,
               "the prefix and " + std::to_string(out.cycles) + " cycle(s) of the suffix are done");
        return;
      }
      if (plan.empty()) {
        refill();  // starts the next step itself
      } else if (!finished) {
        start_step();
      }
    }
  }

  /// An accepting state whose self-loop is true: every continuation satisfies the task.
  bool sink_reached() {
    if (!mission.accepting_sink(q)) return false;
    finish(OutcomeKind::kCompleted, "accepting NBA state " + std::to_string(q) +
                                        " with a true self-loop reached: the task is satisfied");
    return true;
  }

  // ------------------------------------------------------------ targets
  /// The geodesic distance from the robot to p.
  double geodesic(Point p) const {
    auto path_opt = grid.path(pos(), p);
    if (!path_opt) return kInf;
    double d = 0;
    for (std::size_t i = 1; i < path_opt->size(); ++i)
      d += world::distance((*path_opt)[i - 1], (*path_opt)[i]);
    return d;
  }

  /// Gate (and exploration) rebinding: the next place that can satisfy the
  /// step's proposition, N(x): the nearest valid known instance, else the
  /// nearest unsearched region its binding allows. False: nothing is left.
  bool choose_next(const std::string& rule, const std::string& reason) {
    PlanStep& s = plan.front();
    StepTarget old = s.target;
    int prop = s.target.prop;
    if (prop < 0) return false;
    const PropInfo& p = mission.props()[prop];
    StepTarget best;
    double best_d = kInf;
    if (!p.is_region) {
      for (const KnownInstance& k : ex.knowledge_.instances()) {
        if (k.missing || !ex.knowledge_.valid_for(prop, k)) continue;
        if (is_rejected(k.id)) continue;
        double d = geodesic(k.position);
        if (d < best_d) {
          best_d = d;
          best.kind = StepTarget::Kind::kInstance;
          best.prop = prop;
          best.id = k.id;
          best.point = k.position;
        }
      }
      if (best_d == kInf) {
        for (const world::Region* r : ex.knowledge_.unsearched_regions_for(prop)) {
          Point at = region_point(mission.world(), grid, *r);
          double d = geodesic(at);
          if (d < best_d) {
            best_d = d;
            best.kind = StepTarget::Kind::kExplore;
            best.prop = prop;
            best.region = r->name;
            best.point = at;
          }
        }
      }
    }
    if (best_d == kInf) {
      std::string searched;
      for (const world::Region& r : mission.world().map().regions)
        if (ex.knowledge_.searched(r.name)) searched += (searched.empty() ? "" : ", ") + r.name;
      finish(
          OutcomeKind::kInfeasible,
          "no " + p.name + " can be found: every known valid instance was missing" +
              (searched.empty() ? std::string() : " and regions " + searched + " were searched"));
      return false;
    }
    s.target = best;
    ++out.rebinds;
    emit("rebind", {{"rule", rule},
                    {"reason", reason},
                    {"from", target_json(old)},
                    {"to", target_json(best)},
                    {"distance", round3(best_d)}});
    arrived_at = -1;
    spin_start = -1;
    path.clear();
    best_goal_dist = kInf;
    last_progress = now();
    maybe_reroute("after " + rule + " rebinding");
    return true;
  }

  /// Greedy: a perceived valid instance closer than the current target.
  void greedy() {
    if (!ex.opt_.greedy || plan.empty()) return;
    PlanStep& s = plan.front();
    int prop = s.target.prop;
    if (prop < 0 || mission.props()[prop].is_region) return;
    double d_now = s.target.kind == StepTarget::Kind::kInstance
                       ? world::distance(pos(), s.target.point)
                       : kInf;  // exploring: any valid instance seen is better
    const KnownInstance* best = nullptr;
    double best_d = d_now - (std::isinf(d_now) ? 0 : ex.opt_.greedy_margin);
    for (const KnownInstance& k : ex.knowledge_.instances()) {
      if (k.missing || k.id == s.target.id || std::isinf(k.last_seen)) continue;
      if (!ex.knowledge_.valid_for(prop, k)) continue;
      if (is_rejected(k.id)) continue;
      double d = world::distance(pos(), k.position);
      if (d < best_d) best_d = d, best = &k;
    }
    if (!best) return;
    StepTarget old = s.target;
    s.target.kind = StepTarget::Kind::kInstance;
    s.target.id = best->id;
    s.target.point = best->position;
    s.target.region.clear();
    ++out.rebinds;
    bool exploring = old.kind == StepTarget::Kind::kExplore;
    emit("rebind", {{"rule", exploring ? "greedy-explore" : "greedy"},
                    {"reason", exploring ? best->id + " seen while exploring " + old.region
                                         : best->id + " is closer than " + old.id},
                    {"from", target_json(old)},
                    {"to", target_json(s.target)},
                    {"d_old", std::isinf(d_now) ? json(nullptr) : json(round3(d_now))},
                    {"d_new", round3(best_d)}});
    arrived_at = -1;
    spin_start = -1;
    path.clear();
    best_goal_dist = kInf;
    last_progress = now();
    maybe_reroute("after greedy rebinding");
  }

  /// How close the robot must come to the step's target.
  double stop_distance(const StepTarget& t) const {
    if (t.kind == StepTarget::Kind::kInstance) {
      const KnownInstance* k = ex.knowledge_.find(t.id);
      return 0.85 * (k ? k->radius : 1.0);
    }
    return 0.3;
  }

  /// Where the robot drives for target t: instances, a free point within the
  /// stop distance (so the label holds there); other targets, the free point
  /// nearest to the target point within 1.5 m, clear of the obstacles.
  Point goal_for(const StepTarget& t) const {
    double reach = t.kind == StepTarget::Kind::kInstance ? stop_distance(t) : 1.5;
    if (std::optional<int> c = grid.nearest_free(t.point, reach, obstacles)) return grid.centre(*c);
    return t.point;
  }

  /// Whether the robot is at target t.
  bool arrived(const StepTarget& t) const {
    if (t.kind == StepTarget::Kind::kInstance)
      return world::distance(pos(), t.point) <= stop_distance(t) + 0.15;
    return world::distance(pos(), goal_for(t)) <= 0.35;
  }

  /// Gate and exploration bookkeeping at the target. Returns the yaw the
  /// robot should face while there, if any.
  void at_target() {
    PlanStep& s = plan.front();
    StepTarget& t = s.target;
    if (t.kind == StepTarget::Kind::kInstance) {
      KnownInstance* k = ex.knowledge_.find(t.id);
      if (k) t.point = k->position;  // follow moving instances
      if (!k || k->missing) {
        emit("declined", {{"from", q},
                          {"guard_of", step_json(s)},
                          {"label", mission.letter_to_string(letter.value_or(0))},
                          {"reason", t.id + " was found missing"}});
        reject(t.id);
        choose_next("gate", t.id + " is not where it was believed to be");
        return;
      }
    }
    if (!arrived(t)) {
      arrived_at = -1;
      return;
    }
    if (arrived_at < 0) arrived_at = now();
    if (t.kind == StepTarget::Kind::kExplore) {
      if (spin_start < 0) {
        spin_start = now();
        emit("explore", {{"region", t.region}, {"at", xy(pos())}});
      }
      if (now() - spin_start > 2 * M_PI / (0.8 * ex.opt_.max_yaw_rate) + 0.5) {
        ex.knowledge_.mark_searched(t.region);
        emit("searched", {{"region", t.region}});
        choose_next("explore", "nothing valid seen in " + t.region);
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
        if (k && !ex.knowledge_.observed(*k, now())) {
          k->missing = true;
          k->missing_since = now();
          emit("world", {{"change", "missing"},
                         {"id", k->id},
                         {"class", k->object_class},
                         {"at", xy(k->position)},
                         {"source", "gate"}});
        }
        reject(t.id);
        choose_next("gate", t.id + " is not there");
      } else {
        reroute_from_scratch("the planned label was not observed at the target");
        edge_k = 0;
        start_step();
      }
    }
  }

  // ------------------------------------------------------------ motion
  /// Obstacles for the local planner: the objects seen in the last seconds
  /// (people where they are now) and the map's fixed objects not found missing.
  void update_obstacles() {
    obstacles.clear();
    double inflate = mission.world().footprint_radius() + 0.25;
    for (const KnownInstance& k : ex.knowledge_.instances()) {
      if (k.missing) continue;
      // A person is kept where last seen: a few seconds if walking, longer if
      // resting (the camera loses people beside the robot while it turns).
      double keep = !is_person(k.object_class) ? 30.0 : k.moving ? 1.5 : 10.0;
      bool recent = k.last_seen >= now() - keep;
      bool fixed_prior = k.prior && !is_person(k.object_class);
      if (recent || fixed_prior) obstacles.push_back({k.position, inflate});
      // Where it was seen, when that differs (a fixed object off its map
      // position): a point of its visible surface, so the footprint and a
      // margin keep the robot off it.
      if (!std::isnan(k.seen_at.x) && world::distance(k.seen_at, k.position) > 0.05)
        obstacles.push_back({k.seen_at, mission.world().footprint_radius() + 0.1});
    }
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
    const StepTarget& t = plan.front().target;
    world::Pose2 pose = ex.backend_.pose();
    Point x = pose.position();
    Point goal = goal_for(t);
    double d = world::distance(x, t.point);
    double stop = stop_distance(t);
    if (t.kind != StepTarget::Kind::kInstance) d = world::distance(x, goal), stop = 0.3;
    auto face = [&](double yaw) {
      double e = wrap_angle(yaw - pose.yaw);
      cmd.yaw_rate = std::clamp(2.0 * e, -ex.opt_.max_yaw_rate, ex.opt_.max_yaw_rate);
    };
    if (d <= stop) {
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
    bool goal_moved = world::distance(path_goal, t.point) > 0.3;
    if (path.empty() || goal_moved || now() - last_plan > 1.0) {
      last_plan = now();
      auto p = grid.path(x, goal, obstacles);
      if (!p) p = grid.path(x, goal);  // people may move away
      if (p) {
        path = *p;
        path_goal = t.point;
        no_path_since = -1;
      } else {
        path.clear();
        if (no_path_since < 0) no_path_since = now();
      }
    }
    if (path.empty()) return cmd;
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
    double e = wrap_angle(std::atan2(look.y - x.y, look.x - x.x) - pose.yaw);
    cmd.yaw_rate = std::clamp(2.0 * e, -ex.opt_.max_yaw_rate, ex.opt_.max_yaw_rate);
    double v = ex.opt_.max_speed * std::max(0.0, std::cos(e));
    if (std::abs(e) > 0.9) v = 0;
    v = std::min(v, 0.5 + 0.6 * (d - stop));  // slow down near the goal
    cmd.vx = std::max(0.0, v);
    // Progress watch, on the length of the path still to go (a route may lead away from its
    // target for a while, e.g. along a corridor to the stairs).
    double remaining = path.size() > 1 ? world::distance(x, path[1]) : d;
    for (std::size_t i = 2; i < path.size(); ++i)
      remaining += world::distance(path[i - 1], path[i]);
    if (remaining < best_goal_dist - 0.2) best_goal_dist = remaining, last_progress = now();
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
      known->missing = false;  // seen again after the gate gave it up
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
  ++frames;
  perception_us += r.timings.total_us;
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
  for (const PlanStep& s : m.bundle_steps(false)) m.plan.push_back(s);
  m.suffix_template = m.bundle_steps(true);
  if (m.plan.empty()) {
    for (const PlanStep& s : m.suffix_template) m.plan.push_back(s);
    m.prefix_done = true;
  }
  m.start_step();
  m.last_pos = m.pos();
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
    // The observed label; a change is a new letter of the run's word.
    Letter l = knowledge_.observed_label(x, t);
    if (!m.letter || l != *m.letter) m.on_letter(l);
    if (m.finished) break;
    m.refill();
    if (m.plan.empty()) continue;
    m.greedy();
    if (m.finished || m.plan.empty()) continue;
    m.at_target();
    if (m.finished || m.plan.empty()) continue;
    backends::VelocityCommand cmd = m.navigate();
    // Stuck: no progress toward the target for a long while, or no path.
    if ((m.no_path_since >= 0 && t - m.no_path_since > 8.0) || t - m.last_progress > 25.0) {
      const StepTarget& tg = m.plan.front().target;
      m.emit("blocked", {{"target", m.target_json(tg)}, {"at", xy(x)}});
      if (tg.kind == StepTarget::Kind::kInstance) m.reject(tg.id, false);
      if (tg.kind == StepTarget::Kind::kExplore) knowledge_.mark_searched(tg.region);
      if (tg.prop < 0 || !m.choose_next("gate", "the target cannot be reached")) {
        if (!m.finished)
          m.finish(OutcomeKind::kStuck, "the robot cannot reach " + m.target_json(tg).dump());
        break;
      }
      continue;
    }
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
  m.emit("outcome", {{"outcome", to_string(o.kind)},
                     {"reason", o.reason},
                     {"time", round3(o.time)},
                     {"path_length", round3(o.path_length)},
                     {"accepting_visits", o.accepting_visits},
                     {"cycles", o.cycles},
                     {"transitions", o.transitions},
                     {"rebinds", o.rebinds},
                     {"final_state", o.final_state},
                     {"frames", o.frames},
                     {"perception_ms", round3(o.perception_ms)}});
  return o;
}

}  // namespace vrpc::executive
