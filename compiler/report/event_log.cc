#include "compiler/report/event_log.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace vrpc::report {

namespace {

using json = nlohmann::json;

/// A missing or mistyped field (caught per line and turned into a diagnostic).
struct FieldError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const json& field(const json& e, const char* key) {
  auto it = e.find(key);
  if (it == e.end()) throw FieldError(std::string("field '") + key + "' is missing");
  return *it;
}

double number(const json& e, const char* key) {
  const json& v = field(e, key);
  if (!v.is_number()) throw FieldError(std::string("field '") + key + "' must be a number");
  return v.get<double>();
}

double number_or(const json& e, const char* key, double fallback) {
  auto it = e.find(key);
  return it != e.end() && it->is_number() ? it->get<double>() : fallback;
}

int integer(const json& e, const char* key) {
  const json& v = field(e, key);
  if (!v.is_number_integer())
    throw FieldError(std::string("field '") + key + "' must be an integer");
  return v.get<int>();
}

std::string text(const json& e, const char* key) {
  const json& v = field(e, key);
  if (!v.is_string()) throw FieldError(std::string("field '") + key + "' must be a string");
  return v.get<std::string>();
}

std::string text_or(const json& e, const char* key, const std::string& fallback = "") {
  auto it = e.find(key);
  return it != e.end() && it->is_string() ? it->get<std::string>() : fallback;
}

world::Point point(const json& v, const char* key) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw FieldError(std::string("field '") + key + "' must be [x, y]");
  return {v[0].get<double>(), v[1].get<double>()};
}

world::Point point(const json& e, const char* key, bool) {
  return point(field(e, key), key);
}

std::optional<world::Point> point_if(const json& e, const char* key) {
  auto it = e.find(key);
  if (it == e.end() || it->is_null()) return std::nullopt;
  return point(*it, key);
}

RunTarget target(const json& v) {
  if (!v.is_object()) throw FieldError("a target must be an object {kind, at, ...}");
  RunTarget t;
  t.kind = text(v, "kind");
  t.at = point(v, "at", true);
  t.id = text_or(v, "id"), t.region = text_or(v, "region"), t.prop = text_or(v, "prop");
  return t;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string where(world::Point p) {
  return "(" + fmt(p.x) + ", " + fmt(p.y) + ")";
}

std::string target_text(const RunTarget& t) {
  if (t.kind == "instance") return t.id.empty() ? "an instance " + where(t.at) : t.id;
  if (t.kind == "region") return "region " + (t.prop.empty() ? t.region : t.prop);
  if (t.kind == "explore") return "explore " + t.region + (t.prop.empty() ? "" : " for " + t.prop);
  return "point " + where(t.at);
}

std::string edges_text(const json& e) {
  std::string s;
  for (const json& x : e)
    if (x.is_array() && x.size() == 2)
      s += (s.empty() ? "" : ", ") + x[0].dump() + "->" + x[1].dump();
  return s;
}

/// Parses one event of the run into `log`; returns its summary line (empty
/// for the frequent events that are not listed).
std::string read_event(const json& e, const std::string& type, double t, RunLog& log) {
  auto last_pose = [&]() { return log.poses.empty() ? world::Point{} : log.poses.back().at; };
  if (type == "pose") {
    log.poses.push_back(
        {t, point(e, "at", true), number_or(e, "yaw", 0), integer(e, "q"), text_or(e, "gait")});
    return "";
  }
  if (type == "detections") {
    ++log.detection_frames;
    return "";
  }
  if (type == "label") {
    ++log.labels;
    return "";
  }
  if (type == "gait") {
    GaitChange g{t, text(e, "gait"), text_or(e, "reason")};
    log.gaits.push_back(g);
    return "gait " + g.gait + (g.reason.empty() ? "" : ": " + g.reason);
  }
  if (type == "step") {
    RunStep s;
    s.t = t, s.from = integer(e, "from"), s.to = integer(e, "to");
    s.subgoal = static_cast<int>(number_or(e, "subgoal", -1));
    s.phase = text_or(e, "phase"), s.target = target(field(e, "target"));
    log.steps.push_back(s);
    return (s.subgoal >= 0 ? "step: subgoal " + std::to_string(s.subgoal)
                           : std::string("step (re-routed)")) +
           (s.phase.empty() ? "" : " (" + s.phase + ")") + ", NBA " + std::to_string(s.from) +
           " -> " + std::to_string(s.to) + ", to " + target_text(s.target);
  }
  if (type == "transition") {
    RunTransition x;
    x.t = t, x.from = integer(e, "from"), x.to = integer(e, "to"), x.label = text_or(e, "label");
    x.at = point(e, "at", true);
    auto p = e.find("planned");
    x.planned = p == e.end() || !p->is_boolean() || p->get<bool>();
    auto a = e.find("accepting");
    x.accepting = a != e.end() && a->is_boolean() && a->get<bool>();
    log.transitions.push_back(x);
    return "NBA " + std::to_string(x.from) + " -> " + std::to_string(x.to) + " on " + x.label +
           (x.accepting ? " (accepting)" : "") + (x.planned ? "" : " (not planned: re-route)");
  }
  if (type == "world") {
    WorldChange w;
    w.t = t, w.change = text(e, "change"), w.id = text_or(e, "id");
    w.object_class = text_or(e, "class"), w.at = point(e, "at", true);
    w.source = text_or(e, "source");
    log.world.push_back(w);
    return "world: " + w.id + " (" + w.object_class + ") " + w.change + " at " + where(w.at) +
           (w.source.empty() ? "" : " [" + w.source + "]");
  }
  std::string summary;
  std::string kind = type;
  if (type == "declined") {
    std::string guard;
    if (auto g = e.find("guard_of"); g != e.end() && g->is_object()) {
      if (g->contains("edges")) guard = " (planned " + edges_text((*g)["edges"]) + ")";
      if (g->contains("target") && (*g)["target"].is_object())
        guard += " at " + target_text(target((*g)["target"]));
    }
    summary = "gate declined in state " + std::to_string(integer(e, "from")) + guard +
              ": observed " + text_or(e, "label") + "; " + text_or(e, "reason");
  } else if (type == "rebind") {
    std::string rule = text(e, "rule");
    kind = "rebind " + rule;
    std::string from =
        e.contains("from") && e["from"].is_object() ? target_text(target(e["from"])) : "?";
    std::string to = e.contains("to") && e["to"].is_object() ? target_text(target(e["to"])) : "?";
    summary = "rebind (" + rule + "): " + from + " -> " + to + "; " + text_or(e, "reason");
    if (e.contains("distance") && e["distance"].is_number())
      summary += " (" + fmt(e["distance"].get<double>()) + " m)";
    if (e.contains("d_old") && e.contains("d_new") && e["d_old"].is_number() &&
        e["d_new"].is_number())
      summary +=
          " (" + fmt(e["d_old"].get<double>()) + " m -> " + fmt(e["d_new"].get<double>()) + " m)";
  } else if (type == "reroute") {
    auto cost = [&](const char* k) {
      auto it = e.find(k);
      return it != e.end() && it->is_number() ? fmt(it->get<double>()) + " m" : std::string("none");
    };
    std::string order;
    if (auto o = e.find("order"); o != e.end() && o->is_array())
      for (const json& x : *o)
        if (x.is_object()) order += (order.empty() ? "" : ", ") + target_text(target(x));
    summary = "reroute: " + text_or(e, "reason") + "; cost " + cost("old_cost") + " -> " +
              cost("new_cost") + (order.empty() ? "" : "; next " + order);
  } else if (type == "blocked") {
    summary = "blocked going to " +
              (e.contains("target") ? target_text(target(e["target"])) : std::string("?")) +
              (e.contains("cause") ? ": " + text_or(e, "cause") : std::string());
  } else if (type == "shield") {
    summary = "shield: stopped a motion that could have read " + text_or(e, "letter") +
              (e.contains("where") ? " at " + where(point(e, "where", true)) : std::string());
  } else if (type == "switch") {
    return "switch to another run of the NBA: state " + std::to_string(integer(e, "from")) +
           " -> " + std::to_string(integer(e, "to")) + "; " + text_or(e, "reason");
  } else if (type == "research") {
    std::string regions;
    if (auto r = e.find("regions"); r != e.end() && r->is_array())
      for (const json& x : *r)
        if (x.is_string()) regions += (regions.empty() ? "" : ", ") + x.get<std::string>();
    return "search again, thoroughly: " + regions;
  } else if (type == "explore") {
    std::string vp = e.contains("viewpoint") && e["viewpoint"].is_number()
                         ? " (viewpoint " + std::to_string(e["viewpoint"].get<int>()) + ", " +
                               fmt(100 * number_or(e, "seen", 0)) + " % seen)"
                         : std::string();
    return "explore region " + text_or(e, "region") +
           (e.contains("at") ? " from " + where(point(e, "at", true)) : "") + vp;
  } else if (type == "searched") {
    return "searched region " + text_or(e, "region") +
           (e.contains("coverage") && e["coverage"].is_number()
                ? ": " + fmt(100 * e["coverage"].get<double>()) + " % of its observable floor seen"
                : std::string());
  } else if (type == "step_done") {
    return "step done: subgoal " + std::to_string(static_cast<int>(number_or(e, "subgoal", -1))) +
           ", NBA state " + std::to_string(static_cast<int>(number_or(e, "q", -1)));
  } else if (type == "cycle") {
    return "suffix cycle " + std::to_string(static_cast<int>(number_or(e, "cycles", 0))) +
           " completed";
  } else if (type == "outcome") {
    RunOutcome o;
    o.outcome = text(e, "outcome"), o.reason = text_or(e, "reason");
    o.time = number_or(e, "time", t), o.path_length = number_or(e, "path_length", 0);
    o.accepting_visits = static_cast<int>(number_or(e, "accepting_visits", 0));
    o.cycles = static_cast<int>(number_or(e, "cycles", 0));
    o.transitions = static_cast<int>(number_or(e, "transitions", 0));
    o.rebinds = static_cast<int>(number_or(e, "rebinds", 0));
    o.final_state = static_cast<int>(number_or(e, "final_state", 0));
    o.frames = number_or(e, "frames", -1);
    o.perception_ms = number_or(e, "perception_ms", -1);
    log.outcome = o;
    return "outcome " + o.outcome + (o.reason.empty() ? "" : ": " + o.reason);
  } else {
    // An event this reader does not know: listed with its fields; a marker
    // when it says where it happened.
    json rest = e;
    rest.erase("t"), rest.erase("type");
    summary = type + " " + rest.dump();
    if (summary.size() > 200) summary = summary.substr(0, 197) + "...";
    if (!e.contains("at")) return summary;
  }
  std::optional<world::Point> at = point_if(e, "at");
  log.decisions.push_back({t, kind, summary, at ? *at : last_pose()});
  return summary;
}

}  // namespace

bool looks_like_run_log(const std::string& s) {
  std::string first = s.substr(0, s.find('\n'));
  json j = json::parse(first, nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.value("type", json()).is_string() && j["type"] == "run_start";
}

RunLogRead parse_run_log(std::shared_ptr<const SourceFile> src) {
  RunLogRead r;
  RunLog log;
  const std::string& s = src->text();
  std::size_t pos = 0;
  std::uint32_t line = 0;
  bool started = false;
  while (pos < s.size()) {
    std::size_t nl = s.find('\n', pos);
    bool last_unterminated = nl == std::string::npos;
    std::size_t end = last_unterminated ? s.size() : nl;
    ++line;
    Span span{static_cast<std::uint32_t>(pos), static_cast<std::uint32_t>(end)};
    std::string text_line = s.substr(pos, end - pos);
    pos = end + 1;
    if (text_line.find_first_not_of(" \t\r") == std::string::npos) continue;
    json e = json::parse(text_line, nullptr, false);
    if (e.is_discarded() || !e.is_object()) {
      if (last_unterminated && started) {
        r.diags.warning(src, span, "truncated-log",
                        "the last line is incomplete (a run cut short?); it is ignored");
        break;
      }
      r.diags.error(src, span, "line " + std::to_string(line) + " is not a JSON object");
      if (!started) break;
      continue;
    }
    try {
      std::string type = text(e, "type");
      double t = number(e, "t");
      if (!started) {
        if (type != "run_start")
          throw FieldError("the first event must be 'run_start', not '" + type + "'");
        std::string format = text(e, "format");
        if (format != kRunLogFormat)
          throw FieldError("format '" + format + "' is not '" + kRunLogFormat + "'");
        log.version = integer(e, "version");
        if (log.version != kRunLogVersion)
          throw FieldError("run log version " + std::to_string(log.version) +
                           " is not supported (this reader knows version " +
                           std::to_string(kRunLogVersion) + ")");
        log.backend = text_or(e, "backend"), log.task = text_or(e, "task");
        log.spec = text_or(e, "spec"), log.map = text(e, "map");
        log.map_sha256 = text_or(e, "map_sha256"), log.bundle = text_or(e, "bundle");
        log.nba_hoa = text(e, "nba_hoa");
        if (auto p = e.find("propositions"); p != e.end() && p->is_array())
          for (const json& x : *p)
            if (x.is_string()) log.propositions.push_back(x.get<std::string>());
        log.cycles_requested = number_or(e, "cycles", 0);
        log.time_limit = number_or(e, "time_limit", 0);
        started = true;
        continue;
      }
      log.end_time = std::max(log.end_time, t);
      std::size_t decisions = log.decisions.size();
      std::string summary = read_event(e, type, t, log);
      int decision = log.decisions.size() > decisions ? static_cast<int>(decisions) : -1;
      if (!summary.empty()) log.events.push_back({t, type, summary, line, decision});
    } catch (const FieldError& ex) {
      r.diags.error(src, span,
                    std::string(started ? "event" : "run log header") + " on line " +
                        std::to_string(line) + ": " + ex.what());
      if (!started) break;
    }
  }
  if (!started && r.diags.empty()) r.diags.error(src, {0, 0}, "empty run log: no 'run_start' line");
  if (!r.diags.has_errors()) r.log = std::move(log);
  return r;
}

}  // namespace vrpc::report
