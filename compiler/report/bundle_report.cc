#include "compiler/report/bundle_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "compiler/automata/hoa.h"
#include "compiler/report/automaton_view.h"
#include "compiler/report/plot.h"

namespace vrpc::report {

namespace {

world::Point pt(bundle::XY p) {
  return {p.x, p.y};
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string target_text(const bundle::Target& t) {
  if (t.kind == "instance") return t.object_class + " " + t.name;
  if (t.kind == "region") return "region " + t.name;
  if (t.kind == "explore") return "explore for " + t.object_class;
  return t.kind;
}

}  // namespace

std::string short_number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "-" : (v > 0 ? "inf" : "-inf");
  char buf[32];
  if (v == std::floor(v) && std::fabs(v) < 1e12)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

MapOverlay plan_overlay(const bundle::Bundle& b, bool faded) {
  MapOverlay o;
  const std::string pre = faded ? "plan-" : "";
  const double w = faded ? 0.05 : 0.09;
  OverlayLine prefix, suffix;
  for (const bundle::Step& s : b.lasso.prefix) prefix.points.push_back(pt(s.at));
  for (const bundle::Step& s : b.lasso.suffix) suffix.points.push_back(pt(s.at));
  if (!suffix.points.empty()) suffix.points.push_back(suffix.points.front());
  prefix.id = pre + "lasso-prefix", prefix.css_class = "lasso lasso-prefix";
  prefix.color = faded ? "#90a4d4" : "#1f3a93", prefix.width = w;
  prefix.title = "prefix, " + short_number(b.lasso.prefix_cost) + " m";
  suffix.id = pre + "lasso-suffix", suffix.css_class = "lasso lasso-suffix";
  suffix.color = faded ? "#f5c18c" : "#e67e22", suffix.width = w, suffix.dashed = true;
  suffix.title = "suffix (repeated), " + short_number(b.lasso.suffix_cost) + " m";
  // Subgoal paths under the lasso, hidden behind it unless highlighted.
  for (const bundle::Subgoal& g : b.subgoals) {
    OverlayLine l;
    for (bundle::XY p : g.path) l.points.push_back(pt(p));
    l.css_class = "subgoal-path", l.color = "#7f8c8d", l.width = 0.03, l.arrow = false;
    l.subgoal = std::to_string(g.index);
    l.title = "subgoal " + std::to_string(g.index) + " path";
    o.lines.push_back(std::move(l));
  }
  o.lines.push_back(std::move(prefix));
  o.lines.push_back(std::move(suffix));
  for (const bundle::Subgoal& g : b.subgoals)
    for (const bundle::Target& t : g.targets) {
      if (t.kind == "none") continue;
      OverlayMarker m;
      m.at = pt(t.position), m.shape = "diamond", m.radius = 0.18;
      m.color = t.kind == "explore" ? "#8e44ad" : "#16a085";
      m.css_class = "target", m.subgoal = std::to_string(g.index);
      m.title = "subgoal " + std::to_string(g.index) + " target: " + target_text(t);
      o.markers.push_back(std::move(m));
    }
  // One marker per place: subgoals whose locate points (nearly) coincide,
  // typically a prefix subgoal and its suffix repetition, share it.
  std::vector<std::vector<const bundle::Subgoal*>> places;
  for (const bundle::Subgoal& g : b.subgoals) {
    auto near = [&](const std::vector<const bundle::Subgoal*>& pl) {
      return std::hypot(pl[0]->locate.x - g.locate.x, pl[0]->locate.y - g.locate.y) < 0.3;
    };
    auto it = std::find_if(places.begin(), places.end(), near);
    if (it == places.end())
      places.push_back({&g});
    else
      it->push_back(&g);
  }
  for (const auto& pl : places) {
    OverlayMarker m;
    m.at = pt(pl[0]->locate);
    std::string keys;
    for (const bundle::Subgoal* g : pl) {
      m.label += (m.label.empty() ? "" : ",") + std::to_string(g->index);
      m.title += (m.title.empty() ? "" : "\n") + std::string("subgoal ") +
                 std::to_string(g->index) + " (" + g->phase + "): NBA " + std::to_string(g->from) +
                 " -> " + std::to_string(g->to) + " on " + g->guard;
    }
    m.id = pre + "subgoal-" + std::to_string(pl[0]->index), m.css_class = "subgoal";
    m.color = pl[0]->phase == "suffix" ? "#d35400" : "#1f3a93";
    m.radius = (faded ? 0.2 : 0.25) * (pl.size() > 1 ? 1.4 : 1.0);
    m.subgoal = std::to_string(pl[0]->index);
    o.markers.push_back(std::move(m));
  }
  return o;
}

std::set<std::pair<int, int>> plan_edges(const bundle::Bundle& b) {
  std::set<std::pair<int, int>> e;
  for (const bundle::Subgoal& g : b.subgoals)
    for (auto [s, d] : g.edges) e.insert({s, d});
  auto walk = [&](const std::vector<bundle::Step>& steps) {
    for (std::size_t i = 1; i < steps.size(); ++i) e.insert({steps[i - 1].q, steps[i].q});
  };
  std::vector<bundle::Step> all = b.lasso.prefix;
  all.insert(all.end(), b.lasso.suffix.begin(), b.lasso.suffix.end());
  if (!b.lasso.suffix.empty()) all.push_back(b.lasso.suffix.front());
  walk(all);
  return e;
}

automata::Nba bundle_nba(const bundle::Bundle& b) {
  automata::HoaParse p =
      automata::parse_hoa(std::make_shared<SourceFile>("<bundle nba.hoa>", b.nba_hoa));
  if (!p.nba)
    throw std::runtime_error(
        "the bundle's automaton (nba.hoa) does not read: " +
        (p.diags.empty() ? std::string("unknown error") : p.diags.begin()->message));
  return std::move(*p.nba);
}

std::string subgoal_table(const bundle::Bundle& b) {
  std::string t =
      "<table id=\"subgoal-table\">\n<tr><th>#</th><th>phase</th><th>NBA</th><th>guard</th>"
      "<th>targets</th><th>avoid</th><th>path</th></tr>\n";
  for (const bundle::Subgoal& g : b.subgoals) {
    std::vector<std::string> targets, edges;
    for (const bundle::Target& x : g.targets) targets.push_back(target_text(x));
    for (auto [s, d] : g.edges) edges.push_back(std::to_string(s) + "&rarr;" + std::to_string(d));
    if (edges.empty())  // a hold step: the cycle stays in `from`
      edges.push_back(std::to_string(g.from) + "&rarr;" + std::to_string(g.to) + " (hold)");
    double len = 0;
    for (std::size_t i = 1; i < g.path.size(); ++i)
      len += std::hypot(g.path[i].x - g.path[i - 1].x, g.path[i].y - g.path[i - 1].y);
    t += "<tr data-subgoal=\"" + std::to_string(g.index) + "\"><td>" + std::to_string(g.index) +
         "</td><td>" + escape(g.phase) + "</td><td>" + join(edges, ", ") +
         (g.must_fire_immediately ? " (at once)" : "") + "</td><td><code>" + escape(g.guard) +
         "</code></td><td>" + escape(join(targets, ", ")) +
         (g.relies_on_exploration ? " <em>(exploration)</em>" : "") + "</td><td><code>" +
         escape(join(g.avoid, ", ")) + "</code></td><td>" +
         short_number(std::round(len * 100) / 100) + " m, " + std::to_string(g.path.size()) +
         " pts</td></tr>\n";
  }
  return t + "</table>\n";
}

std::string convergence_plots(const bundle::PlannerInfo& p) {
  Series by_time, by_iter;
  by_time.label = by_iter.label = "best cost (m)";
  for (const std::vector<double>& row : p.history) {
    if (row.size() < 3) continue;
    by_iter.points.push_back({row[0], row[2]});
    by_time.points.push_back({row[1], row[2]});
  }
  auto stat = [&](const char* k) {
    auto it = p.stats.find(k);
    return it == p.stats.end() ? 0.0 : it->second;
  };
  PlotOptions t, i;
  t.id = "plot-time", t.title = "cost over time", t.x_label = "seconds", t.y_label = "cost (m)";
  t.x_max = stat("seconds");
  i.id = "plot-iterations", i.title = "cost over iterations", i.x_label = "iterations";
  i.y_label = "cost (m)", i.x_max = stat("iterations");
  std::string s = "<div class=\"grid\"><div class=\"figure\">" + line_plot({by_time}, t) +
                  "</div><div class=\"figure\">" + line_plot({by_iter}, i) + "</div></div>\n";
  s += "<p>" + std::to_string(by_iter.points.size()) + " improvement" +
       (by_iter.points.size() == 1 ? "" : "s") + " recorded";
  if (!by_iter.points.empty())
    s += "; first solution " + short_number(by_iter.points.front().second) + " m at iteration " +
         short_number(by_iter.points.front().first) + " (" +
         short_number(by_time.points.front().first) + " s), final " +
         short_number(by_iter.points.back().second) + " m";
  return s + ".</p>\n";
}

Page bundle_report(const bundle::Bundle& b, const world::Map& map) {
  Page page;
  page.title = "Mission report: " + b.spec.path;
  page.subtitle = b.generator + " bundle (format " + b.format + " v" + std::to_string(b.version) +
                  "), map " + (map.name.empty() ? b.map.path : map.name);
  std::vector<std::pair<std::string, std::string>> summary = {
      {"task", b.task},
      {"planner", b.planner.name + ", " + b.planner.status},
      {"cost", short_number(b.lasso.cost) + " m = prefix " + short_number(b.lasso.prefix_cost) +
                   " m + " + short_number(b.lasso.beta) + " x suffix " +
                   short_number(b.lasso.suffix_cost) + " m"},
      {"lasso", std::to_string(b.lasso.prefix.size()) + " prefix + " +
                    std::to_string(b.lasso.suffix.size()) + " suffix waypoints"},
      {"subgoals", std::to_string(b.subgoals.size())},
      {"mission", b.spec.path + " (sha256 " + b.spec.sha256.substr(0, 12) + "…)"},
      {"map", b.map.path + " (sha256 " + b.map.sha256.substr(0, 12) + "…)"},
  };
  page.sections.push_back({"summary", "Summary", key_value_table(summary)});

  std::string m =
      "<p class=\"legend\"><span><i class=\"swatch\" style=\"background:#1f3a93\"></i>prefix"
      "</span><span><i class=\"swatch\" style=\"background:#e67e22\"></i>suffix (cycle)</span>"
      "<span>&#9679; subgoal (at its locate point)</span><span>&#9670; target</span>"
      "<span><i class=\"swatch\" style=\"background:#f4d03f\"></i>terrain</span></p>\n"
      "<p class=\"layers\"><label><input type=\"checkbox\" data-layer=\"lasso\" checked> lasso"
      "</label><label><input type=\"checkbox\" data-layer=\"subgoal\" checked> subgoals</label>"
      "<label><input type=\"checkbox\" data-layer=\"target\" checked> targets</label>"
      "<label><input type=\"checkbox\" data-layer=\"subgoal-path\" checked> subgoal paths"
      "</label></p>\n";
  m += "<div class=\"figure\">" + map_view_svg(map, plan_overlay(b)) + "</div>\n";
  page.sections.push_back({"map-section", "Map and plan", m});

  automata::Nba nba = bundle_nba(b);
  AutomatonStyle style;
  style.plan_edges = plan_edges(b);
  std::size_t acc = 0;
  for (bool a : nba.accepting) acc += a;
  std::string a = "<p>" + std::to_string(nba.num_states()) + " states (" + std::to_string(acc) +
                  " accepting, double green), " + std::to_string(nba.num_edges()) +
                  " edges; the plan's edges are thick blue.</p>\n<div class=\"figure\">" +
                  automaton_svg(nba, style) + "</div>\n";
  page.sections.push_back({"automaton-section", "Büchi automaton", a});

  page.sections.push_back({"subgoals", "Subgoals", subgoal_table(b)});
  page.sections.push_back({"convergence", "Planner convergence", convergence_plots(b.planner)});

  std::vector<std::pair<std::string, std::string>> stats, params;
  for (const auto& [k, v] : b.planner.stats) stats.push_back({k, short_number(v)});
  for (const auto& [k, v] : b.planner.params) params.push_back({k, short_number(v)});
  std::string props =
      "<table id=\"proposition-table\"><tr><th>proposition</th><th>kind</th><th>class</th>"
      "<th>binding</th></tr>\n";
  for (const bundle::Proposition& p : b.propositions)
    props += "<tr><td><code>" + escape(p.name) + "</code></td><td>" + escape(p.kind) + "</td><td>" +
             escape(p.object_class) + "</td><td><code>" + escape(p.binding) + "</code></td></tr>\n";
  props += "</table>\n";
  std::string st = "<div class=\"grid\"><div><h3>planner statistics</h3>" + key_value_table(stats) +
                   "</div><div><h3>parameters</h3>" + key_value_table(params) +
                   "</div><div><h3>propositions</h3>" + props + "</div></div>\n";
  page.sections.push_back({"statistics", "Statistics", st});
  page.sections.push_back(
      {"mission", "Mission file", "<pre id=\"mission-text\">" + escape(b.spec_text) + "</pre>"});
  return page;
}

}  // namespace vrpc::report
