#include "compiler/report/run_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "compiler/automata/hoa.h"
#include "compiler/report/automaton_view.h"
#include "compiler/report/bundle_report.h"
#include "compiler/report/plot.h"

namespace vrpc::report {

namespace {

const char* kStateColors[] = {"#aec7e8", "#ffbb78", "#c5b0d5", "#c49c94",
                              "#f7b6d2", "#dbdb8d", "#9edae5", "#c7c7c7"};

std::string gait_color(const std::string& g) {
  if (g == "trot") return "#c0392b";
  if (g == "walk") return "#27ae60";
  return "#8e44ad";
}

std::string decision_color(const std::string& kind) {
  if (kind == "declined") return "#e74c3c";
  if (kind.rfind("rebind", 0) == 0) return "#f39c12";
  if (kind == "reroute") return "#8e44ad";
  if (kind == "blocked") return "#7f8c8d";
  return "#34495e";
}

std::string secs(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", t);
  return buf;
}

/// A CSS-class-safe word.
std::string word(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return out;
}

/// Stretches [t0, t1) of a value along the run.
struct Stretch {
  double t0 = 0, t1 = 0;
  std::string value;
};

std::vector<Stretch> nba_stretches(const RunLog& log) {
  std::vector<Stretch> out;
  int q = !log.transitions.empty() ? log.transitions.front().from
                                   : (!log.poses.empty() ? log.poses.front().q : 0);
  double t = 0;
  for (const RunTransition& x : log.transitions) {
    if (x.t > t) out.push_back({t, x.t, std::to_string(q)});
    q = x.to, t = std::max(t, x.t);
  }
  if (log.end_time > t || out.empty())
    out.push_back({t, std::max(log.end_time, t), std::to_string(q)});
  return out;
}

std::vector<Stretch> gait_stretches(const RunLog& log) {
  std::vector<Stretch> out;
  for (std::size_t i = 0; i < log.gaits.size(); ++i) {
    double t1 = i + 1 < log.gaits.size() ? log.gaits[i + 1].t : log.end_time;
    if (!out.empty() && out.back().value == log.gaits[i].gait)
      out.back().t1 = t1;
    else
      out.push_back({log.gaits[i].t, t1, log.gaits[i].gait});
  }
  return out;
}

}  // namespace

MapOverlay run_overlay(const RunLog& log, bool with_targets) {
  MapOverlay o;
  if (with_targets)
    for (const RunStep& s : log.steps) {
      OverlayMarker m;
      m.at = s.target.at, m.shape = "diamond", m.radius = 0.18, m.css_class = "target";
      m.color = s.target.kind == "explore" ? "#8e44ad" : "#16a085";
      m.title = "step target at " + secs(s.t) + ": " + s.target.kind + " " +
                (s.target.id.empty() ? s.target.region : s.target.id);
      o.markers.push_back(std::move(m));
    }
  // The trajectory, one polyline per gait stretch (sharing the boundary pose).
  for (std::size_t i = 0; i < log.poses.size();) {
    std::size_t j = i;
    OverlayLine l;
    const std::string& g = log.poses[i].gait;
    while (j < log.poses.size() && log.poses[j].gait == g) l.points.push_back(log.poses[j++].at);
    if (j < log.poses.size()) l.points.push_back(log.poses[j].at);
    l.css_class = "trajectory gait-" + word(g.empty() ? "unknown" : g);
    l.color = gait_color(g), l.width = 0.07, l.arrow = j >= log.poses.size();
    l.title = "executed, " + (g.empty() ? std::string("gait unknown") : g) + ", " +
              secs(log.poses[i].t) + " to " + secs(log.poses[j - 1].t);
    if (i == 0) l.id = "trajectory";
    o.lines.push_back(std::move(l));
    i = j;
  }
  for (const WorldChange& w : log.world) {
    OverlayMarker m;
    m.at = w.at, m.radius = 0.14, m.css_class = "perceived perceived-" + word(w.change);
    m.color = w.change == "missing" ? "#95a5a6" : "#2980b9";
    m.title = secs(w.t) + ": " + w.id + " (" + w.object_class + ") " + w.change +
              (w.source.empty() ? "" : ", from " + w.source);
    o.markers.push_back(std::move(m));
  }
  for (const RunTransition& x : log.transitions) {
    OverlayMarker m;
    m.at = x.at, m.radius = 0.1, m.css_class = "transition";
    m.color = x.accepting ? "#1e7d32" : (x.planned ? "#1f3a93" : "#e74c3c");
    m.title = secs(x.t) + ": NBA " + std::to_string(x.from) + " -> " + std::to_string(x.to) +
              " on " + x.label + (x.planned ? "" : " (not planned)");
    o.markers.push_back(std::move(m));
  }
  for (std::size_t i = 0; i < log.decisions.size(); ++i) {
    const Decision& d = log.decisions[i];
    OverlayMarker m;
    m.at = d.at, m.shape = "square", m.radius = 0.22;
    m.id = "decision-" + std::to_string(i);
    m.css_class = "decision decision-" + word(d.kind);
    m.color = decision_color(d.kind);
    m.label = d.kind == "reroute"
                  ? "N"
                  : std::string(
                        1, static_cast<char>(std::toupper(static_cast<unsigned char>(d.kind[0]))));
    m.title = secs(d.t) + ": " + d.text;
    m.subgoal = "d" + std::to_string(i);  // hover-linked with its event table row
    o.markers.push_back(std::move(m));
  }
  return o;
}

std::string timeline_svg(const RunLog& log, const std::vector<bool>& accepting) {
  const double W = 1100, left = 90, right = 16, lane_h = 26, gap = 8, top = 10;
  const char* lanes[] = {"NBA state", "gait", "steps", "events"};
  const double H = top + 4 * (lane_h + gap) + 34;
  double t1 = std::max(log.end_time, 1e-3);
  auto X = [&](double t) { return left + t / t1 * (W - left - right); };
  auto lane_y = [&](int i) { return top + i * (lane_h + gap); };
  std::string s =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"timeline\" class=\"timeline\" "
      "width=\"" +
      num(W) + "\" height=\"" + num(H) + "\" viewBox=\"0 0 " + num(W) + " " + num(H) +
      "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (int i = 0; i < 4; ++i)
    s += "<text x=\"" + num(left - 8) + "\" y=\"" + num(lane_y(i) + lane_h / 2 + 4) +
         "\" text-anchor=\"end\" fill=\"#444\">" + lanes[i] + "</text>\n";
  auto bands = [&](int lane, const char* cls, const std::vector<Stretch>& st, auto color,
                   const std::string& what) {
    s += "<g class=\"" + std::string(cls) + "\">\n";
    for (const Stretch& b : st) {
      double x0 = X(b.t0), w = std::max(X(b.t1) - x0, 0.5);
      s += "<rect x=\"" + num(x0) + "\" y=\"" + num(lane_y(lane)) + "\" width=\"" + num(w) +
           "\" height=\"" + num(lane_h) + "\" fill=\"" + color(b.value) +
           "\" stroke=\"white\" stroke-width=\"0.5\"><title>" + escape(what + " " + b.value) +
           ", " + secs(b.t0) + " to " + secs(b.t1) + "</title></rect>\n";
      if (w > 8.0 * static_cast<double>(b.value.size()) + 4)
        s += "<text x=\"" + num(x0 + w / 2) + "\" y=\"" + num(lane_y(lane) + lane_h / 2 + 4) +
             "\" text-anchor=\"middle\" pointer-events=\"none\">" + escape(b.value) + "</text>\n";
    }
    s += "</g>\n";
  };
  bands(
      0, "lane-nba", nba_stretches(log),
      [&](const std::string& v) {
        int q = std::stoi(v);
        bool acc = q >= 0 && static_cast<std::size_t>(q) < accepting.size() && accepting[q];
        return std::string(acc ? "#81c784" : kStateColors[q % 8]);
      },
      "NBA state");
  bands(
      1, "lane-gait", gait_stretches(log), [&](const std::string& v) { return gait_color(v); },
      "gait");
  std::vector<Stretch> steps;
  for (std::size_t i = 0; i < log.steps.size(); ++i) {
    const RunStep& st = log.steps[i];
    double end = i + 1 < log.steps.size() ? log.steps[i + 1].t : log.end_time;
    steps.push_back({st.t, end, st.subgoal >= 0 ? std::to_string(st.subgoal) : "r"});
  }
  bands(
      2, "lane-steps", steps,
      [&](const std::string& v) { return std::string(v == "r" ? "#f5b041" : "#d6eaf8"); },
      "subgoal");
  s += "<g class=\"lane-events\">\n";
  for (const LogEvent& e : log.events) {
    std::string color = e.type == "transition" ? "#1f3a93"
                        : e.type == "world"    ? "#2980b9"
                        : e.type == "outcome"  ? "#000"
                                               : decision_color(e.type);
    double x = X(e.t), y = lane_y(3);
    s += "<g class=\"event event-" + word(e.type) + "\"><title>" +
         escape(secs(e.t) + ": " + e.text) + "</title><rect x=\"" + num(x - 3) + "\" y=\"" +
         num(y) + "\" width=\"6\" height=\"" + num(lane_h) +
         "\" fill=\"transparent\"/><line x1=\"" + num(x) + "\" x2=\"" + num(x) + "\" y1=\"" +
         num(y + 2) + "\" y2=\"" + num(y + lane_h - 2) + "\" stroke=\"" + color +
         "\" stroke-width=\"2\"/></g>\n";
  }
  s += "</g>\n";
  double axis_y = lane_y(4) + 2;
  s += "<g class=\"axis\" fill=\"#444\"><line x1=\"" + num(left) + "\" x2=\"" + num(W - right) +
       "\" y1=\"" + num(axis_y) + "\" y2=\"" + num(axis_y) + "\" stroke=\"#999\"/>\n";
  for (double t : nice_ticks(0, t1, 10))
    s += "<line x1=\"" + num(X(t)) + "\" x2=\"" + num(X(t)) + "\" y1=\"" + num(axis_y) +
         "\" y2=\"" + num(axis_y + 4) + "\" stroke=\"#999\"/><text x=\"" + num(X(t)) + "\" y=\"" +
         num(axis_y + 16) + "\" text-anchor=\"middle\">" + short_number(t) + "</text>\n";
  s += "<text x=\"" + num(W - right) + "\" y=\"" + num(axis_y + 30) +
       "\" text-anchor=\"end\">seconds</text></g>\n";
  return s + "</svg>\n";
}

Page run_report(const RunLog& log, const world::Map& map, const bundle::Bundle* plan) {
  Page page;
  page.title = "Run report: " + (log.spec.empty() ? std::string("mission") : log.spec);
  page.subtitle = "backend " + log.backend + ", map " + (map.name.empty() ? log.map : map.name) +
                  ", event log format " + kRunLogFormat + " v" + std::to_string(log.version);

  std::string out;
  if (log.outcome) {
    const RunOutcome& o = *log.outcome;
    bool ok = o.outcome == "completed";
    out += "<p class=\"" + std::string(ok ? "outcome-ok" : "outcome-bad") + "\">" +
           escape(o.outcome) + "</p>\n";
    std::vector<std::pair<std::string, std::string>> rows = {
        {"reason", o.reason},
        {"time", secs(o.time)},
        {"path length", short_number(o.path_length) + " m"},
        {"accepting visits", std::to_string(o.accepting_visits)},
        {"suffix cycles", std::to_string(o.cycles)},
        {"NBA transitions", std::to_string(o.transitions)},
        {"rebinds", std::to_string(o.rebinds)},
        {"final NBA state", std::to_string(o.final_state)},
        {"task", log.task},
        {"events", std::to_string(log.events.size()) + " listed, " +
                       std::to_string(log.poses.size()) + " poses, " + std::to_string(log.labels) +
                       " labels, " + std::to_string(log.detection_frames) + " detection frames"}};
    if (o.frames >= 0)
      rows.push_back({"camera frames",
                      short_number(o.frames) +
                          (o.perception_ms >= 0 ? ", perception " + short_number(o.perception_ms) +
                                                      " ms a frame on average"
                                                : std::string())});
    out += key_value_table(rows);
  } else {
    out += "<p class=\"outcome-bad\">no outcome</p>\n<p>The log ends at " + secs(log.end_time) +
           " without an outcome line: the run was cut short.</p>\n";
  }
  page.sections.push_back({"outcome", "Outcome", out});

  MapOverlay overlay;
  if (plan) overlay = plan_overlay(*plan, /*faded=*/true);
  MapOverlay run = run_overlay(log, /*with_targets=*/plan == nullptr);
  overlay.lines.insert(overlay.lines.end(), run.lines.begin(), run.lines.end());
  overlay.markers.insert(overlay.markers.end(), run.markers.begin(), run.markers.end());
  std::string m =
      "<p class=\"legend\"><span><i class=\"swatch\" style=\"background:#c0392b\"></i>executed "
      "(trot)</span><span><i class=\"swatch\" style=\"background:#27ae60\"></i>executed (walk)"
      "</span>" +
      std::string(plan ? "<span><i class=\"swatch\" style=\"background:#90a4d4\"></i>planned "
                         "prefix</span><span><i class=\"swatch\" style=\"background:#f5c18c\">"
                         "</i>planned suffix</span>"
                       : "<span>&#9670; step target</span>") +
      "<span>&#9632; decision (D declined by the gate, R rebind, N new route, B blocked, C "
      "contact; hover for the reason)</span><span style=\"color:#2980b9\">&#9679; perceived "
      "instance</span></p>\n"
      "<p class=\"layers\"><label><input type=\"checkbox\" data-layer=\"trajectory\" checked> "
      "trajectory</label><label><input type=\"checkbox\" data-layer=\"decision\" checked> "
      "decisions</label><label><input type=\"checkbox\" data-layer=\"perceived\" checked> "
      "perceived</label><label><input type=\"checkbox\" data-layer=\"lasso\" checked> plan"
      "</label></p>\n";
  m += "<div class=\"figure\">" + map_view_svg(map, overlay, "run-map") + "</div>\n";
  page.sections.push_back({"run-map-section", "Executed trajectory over the plan", m});

  automata::HoaParse hp =
      automata::parse_hoa(std::make_shared<SourceFile>("<run log nba_hoa>", log.nba_hoa));
  if (!hp.nba)
    throw std::runtime_error(
        "the run log's automaton (nba_hoa) does not read: " +
        (hp.diags.empty() ? std::string("unknown error") : hp.diags.begin()->message));
  const automata::Nba& nba = *hp.nba;
  AutomatonStyle style;
  style.id_prefix = "run_nba";
  style.visited.assign(nba.num_states(), false);
  auto visit = [&](int q) {
    if (q >= 0 && static_cast<std::size_t>(q) < style.visited.size()) style.visited[q] = true;
  };
  for (const PoseSample& p : log.poses) visit(p.q);
  for (const RunTransition& x : log.transitions) {
    visit(x.from), visit(x.to);
    style.plan_edges.insert({x.from, x.to});
  }
  std::size_t nvis = std::count(style.visited.begin(), style.visited.end(), true);
  page.sections.push_back(
      {"run-automaton-section", "Büchi automaton",
       "<p>" + std::to_string(nvis) + " of " + std::to_string(nba.num_states()) +
           " states visited (orange border); the transitions taken are thick blue; accepting "
           "states are double and green.</p>\n<div class=\"figure\">" +
           automaton_svg(nba, style, "run-automaton") + "</div>\n"});

  page.sections.push_back({"timeline-section", "Timeline",
                           "<div class=\"figure\">" + timeline_svg(log, nba.accepting) +
                               "</div>\n<p>Hover a band or an event mark for details.</p>\n"});

  std::string t =
      "<table id=\"event-table\">\n<tr><th>t</th><th>event</th><th>what</th>"
      "<th>line</th></tr>\n";
  for (const LogEvent& e : log.events)
    t += "<tr class=\"event-" + word(e.type) + "\"" +
         (e.decision >= 0 ? " data-subgoal=\"d" + std::to_string(e.decision) + "\"" : "") +
         "><td>" + secs(e.t) + "</td><td>" + escape(e.type) + "</td><td>" + escape(e.text) +
         "</td><td>" + std::to_string(e.line) + "</td></tr>\n";
  t += "</table>\n";
  page.sections.push_back({"events", "Events", t});
  return page;
}

}  // namespace vrpc::report
