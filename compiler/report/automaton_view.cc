#include "compiler/report/automaton_view.h"

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/dot.h"
#include "compiler/report/graphviz.h"
#include "compiler/report/html.h"

namespace vrpc::report {

namespace {

/// Labels and tooltips: lines left-justified.
std::string dot_quote(std::string_view s) {
  return automata::dot_quote(s, "\\l");
}

}  // namespace

std::string display_guard(const std::string& g) {
  std::string out;
  for (char c : g)
    if (c != '"') out += c;
  return out;
}

std::string guard_lines(const std::string& g) {
  std::string out;
  int depth = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    char c = g[i];
    if (c == '(' || c == '{') ++depth;
    if (c == ')' || c == '}') --depth;
    if (depth == 0 && c == ' ' && i + 2 < g.size() && g[i + 1] == '|' && g[i + 2] == ' ') {
      out += "\n| ";
      i += 2;
      continue;
    }
    out += c;
  }
  return out;
}

std::string automaton_dot(const automata::Nba& nba, const AutomatonStyle& st) {
  const std::string& p = st.id_prefix;
  std::string d = "digraph \"nba\" {\n  rankdir=LR;\n  bgcolor=\"white\";\n";
  d += "  node [shape=circle, fontname=\"Helvetica\", fontsize=12, style=filled, "
       "fillcolor=\"#f5f5f5\"];\n  edge [fontname=\"Helvetica\", fontsize=10];\n";
  if (!st.label.empty()) d += "  label=" + dot_quote(st.label) + ";\n  labelloc=\"t\";\n";
  if (nba.num_states() > 0)
    d += "  init [label=\"\", shape=point, width=0.08, id=\"" + p + "_init\"];\n  init -> " +
         std::to_string(nba.initial) + " [id=\"" + p + "_init_edge\"];\n";
  for (automata::StateId q = 0; q < nba.num_states(); ++q) {
    bool acc = nba.accepting[q];
    bool vis = q < st.visited.size() && st.visited[q];
    std::string cls = std::string("state") + (acc ? " accepting" : "") + (vis ? " visited" : "");
    d += "  " + std::to_string(q) + " [id=\"" + p + "_q" + std::to_string(q) + "\", class=\"" +
         cls + "\"";
    if (acc) d += ", shape=doublecircle, color=\"#1e7d32\", fillcolor=\"#c8e6c9\"";
    if (vis)
      d += ", penwidth=3, color=\"#e65100\"" + std::string(acc ? "" : ", fillcolor=\"#ffe0b2\"");
    std::string tip = "state " + std::to_string(q) + (acc ? " (accepting)" : "") +
                      (q == nba.initial ? " (initial)" : "");
    if (q < nba.names.size() && !nba.names[q].empty()) tip += ": " + nba.names[q];
    d += ", tooltip=" + dot_quote(tip) + "];\n";
  }
  for (automata::StateId q = 0; q < nba.num_states(); ++q)
    for (const automata::NbaEdge& e : nba.out[q]) {
      bool plan = st.plan_edges.count({static_cast<int>(q), static_cast<int>(e.dst)}) > 0;
      std::string g = display_guard(automata::bdd_to_string(e.guard));
      d += "  " + std::to_string(q) + " -> " + std::to_string(e.dst) + " [id=\"" + p + "_e" +
           std::to_string(q) + "_" + std::to_string(e.dst) + "\", class=\"" + (plan ? "plan" : "") +
           "\", label=" + dot_quote(guard_lines(g) + "\n") +
           ", tooltip=" + dot_quote(std::to_string(q) + " -> " + std::to_string(e.dst) + ": " + g);
      if (plan) d += ", penwidth=2.5, color=\"#1f3a93\", fontcolor=\"#1f3a93\"";
      d += "];\n";
    }
  return d + "}\n";
}

std::string automaton_svg(const automata::Nba& nba, const AutomatonStyle& style,
                          const std::string& id) {
  std::string svg = strip_svg_prolog(run_dot(automaton_dot(nba, style), "svg"));
  if (svg.rfind("<svg", 0) == 0)
    svg = "<svg id=\"" + escape(id) + "\" class=\"automaton\"" + svg.substr(4);
  return svg;
}

}  // namespace vrpc::report
