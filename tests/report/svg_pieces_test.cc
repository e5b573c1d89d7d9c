// Unit tests of the report's pieces: escaping, the map frame, overlays,
// plots, automaton DOT and graphviz.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "compiler/automata/translate.h"
#include "compiler/ltl/formula.h"
#include "compiler/report/automaton_view.h"
#include "compiler/report/graphviz.h"
#include "compiler/report/html.h"
#include "compiler/report/map_view.h"
#include "compiler/report/plot.h"
#include "compiler/report/write_report.h"
#include "compiler/world/svg.h"

namespace vrpc::report {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

world::Map small_map() {
  world::Map m;
  m.name = "a <small> & \"odd\" map";
  m.bounds = {{0, 0}, {10, 4}};
  world::Region r;
  r.name = "A";
  r.polygon = {{0, 0}, {5, 0}, {5, 4}, {0, 4}};
  m.regions.push_back(r);
  m.robot.start = {1, 1, 0};
  return m;
}

TEST(Escape, ReplacesMarkupCharacters) {
  EXPECT_EQ(escape("a<b & c>\"d\" 'e'"), "a&lt;b &amp; c&gt;&quot;d&quot; &#39;e&#39;");
  EXPECT_EQ(escape("plain"), "plain");
  EXPECT_EQ(escape(""), "");
}

TEST(Num, FixedThreeDecimalsNoNegativeZero) {
  EXPECT_EQ(num(1.23456), "1.235");
  EXPECT_EQ(num(-0.0001), "0.000");
  EXPECT_EQ(num(-2), "-2.000");
  EXPECT_EQ(num(std::nan("")), "0");
}

TEST(MapFrame, FlipsYAndAddsTheMargin) {
  MapFrame f{{{2, 1}, {12, 5}}};
  world::Point lo = f.to_view({2, 1}), hi = f.to_view({12, 5});
  EXPECT_DOUBLE_EQ(lo.x, 0.5);
  EXPECT_DOUBLE_EQ(lo.y, 4.5);  // the bottom-left corner is near the bottom of the picture
  EXPECT_DOUBLE_EQ(hi.x, 10.5);
  EXPECT_DOUBLE_EQ(hi.y, 0.5);  // north at the top
  EXPECT_DOUBLE_EQ(f.view_width(), 11);
  EXPECT_DOUBLE_EQ(f.view_height(), 5);
}

TEST(MapFrame, AgreesWithMapToSvg) {
  // The overlay is drawn in map_to_svg's frame: same viewBox, and a region
  // label placed by map_to_svg at the point the frame computes.
  world::Map m = small_map();
  std::string svg = world::map_to_svg(m);
  MapFrame f{m.bounds};
  EXPECT_NE(svg.find("viewBox=\"0 0 " + num(f.view_width()) + " " + num(f.view_height()) + "\""),
            std::string::npos);
  // map_to_svg writes region A's name at (centre x, max y - 0.7).
  world::Point v = f.to_view({2.5, 4 - 0.7});
  EXPECT_NE(svg.find("<text x=\"" + num(v.x) + "\" y=\"" + num(v.y) + "\""), std::string::npos)
      << svg;
}

TEST(Overlay, EscapesTitlesAndDrawsInViewCoordinates) {
  MapFrame f{{{0, 0}, {10, 4}}};
  MapOverlay o;
  OverlayLine l;
  l.points = {{0, 0}, {10, 4}};
  l.id = "lasso-prefix";
  l.title = "cost < 5 & \"short\"";
  o.lines.push_back(l);
  OverlayMarker m;
  m.at = {1, 1};
  m.label = "<0>";
  m.title = "a & b";
  m.shape = "square";
  o.markers.push_back(m);
  std::string s = overlay_svg(f, o);
  EXPECT_NE(s.find("id=\"lasso-prefix\""), std::string::npos);
  EXPECT_NE(s.find("points=\"0.500,4.500 10.500,0.500\""), std::string::npos) << s;
  EXPECT_NE(s.find("<title>cost &lt; 5 &amp; &quot;short&quot;</title>"), std::string::npos);
  EXPECT_NE(s.find("&lt;0&gt;"), std::string::npos);
  EXPECT_EQ(s.find("<0>"), std::string::npos);
  EXPECT_NE(s.find("<rect x=\"1.250\" y=\"3.250\""), std::string::npos) << s;
}

TEST(Overlay, EmptyLinesAreSkipped) {
  MapOverlay o;
  o.lines.push_back({});
  EXPECT_EQ(count(overlay_svg(MapFrame{{{0, 0}, {1, 1}}}, o), "<polyline"), 0u);
}

TEST(MapView, EmbedsTheMapWithAnIdAndTheOverlay) {
  world::Map m = small_map();
  MapOverlay o;
  OverlayLine l;
  l.points = {{1, 1}, {4, 3}};
  l.id = "lasso-prefix";
  o.lines.push_back(l);
  std::string s = map_view_svg(m, o, "my-map");
  EXPECT_EQ(s.rfind("<svg id=\"my-map\" class=\"map\"", 0), 0u) << s.substr(0, 80);
  EXPECT_EQ(count(s, "<svg"), 1u);
  EXPECT_EQ(count(s, "</svg>"), 1u);
  EXPECT_NE(s.find("id=\"my-map-arrow\""), std::string::npos);
  EXPECT_NE(s.find("url(#my-map-arrow)"), std::string::npos);
  EXPECT_NE(s.find("id=\"lasso-prefix\""), std::string::npos);
  EXPECT_NE(s.find("a &lt;small&gt; &amp; &quot;odd&quot; map"), std::string::npos);
  EXPECT_LT(s.find("id=\"lasso-prefix\""), s.rfind("</svg>"));
}

TEST(Plot, NiceTicks) {
  EXPECT_EQ(nice_ticks(0, 10), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(48.2, 52.9), (std::vector<double>{49, 50, 51, 52}));
  EXPECT_EQ(nice_ticks(3, 3), (std::vector<double>{3}));
  std::vector<double> t = nice_ticks(0, 0.047);
  ASSERT_GE(t.size(), 3u);
  EXPECT_NEAR(t[1] - t[0], 0.01, 1e-12);
}

TEST(Plot, EmptyHistorySaysNoData) {
  PlotOptions o;
  o.id = "plot-time";
  o.title = "cost <over> time";
  std::string s = line_plot({}, o);
  EXPECT_NE(s.find("id=\"plot-time\""), std::string::npos);
  EXPECT_NE(s.find("no data"), std::string::npos);
  EXPECT_EQ(s.find("<polyline"), std::string::npos);
  EXPECT_NE(s.find("cost &lt;over&gt; time"), std::string::npos);
  Series empty;
  EXPECT_NE(line_plot({empty}, o).find("no data"), std::string::npos);
  Series nan;
  nan.points = {{std::nan(""), 1}};
  EXPECT_NE(line_plot({nan}, o).find("no data"), std::string::npos);
}

TEST(Plot, OnePolylineAndOneCirclePerPoint) {
  Series s;
  s.points = {{1, 52.7}, {2, 50}, {10, 48.4}};
  s.label = "best & cost";
  PlotOptions o;
  o.x_max = 20;
  std::string p = line_plot({s}, o);
  EXPECT_EQ(count(p, "<polyline class=\"series\""), 1u);
  EXPECT_EQ(count(p, "<circle class=\"point\""), 3u);
  EXPECT_NE(p.find("best &amp; cost"), std::string::npos);
  EXPECT_EQ(p.find("no data"), std::string::npos);
  // A single point still plots (degenerate ranges are widened).
  Series one;
  one.points = {{5, 5}};
  EXPECT_EQ(count(line_plot({one}, {}), "<circle class=\"point\""), 1u);
}

TEST(AutomatonView, GuardLinesSplitTopLevelDisjunctionsOnly) {
  EXPECT_EQ(guard_lines("a & b | !c"), "a & b\n| !c");
  EXPECT_EQ(guard_lines("doctor^{B | C} & (x | y)"), "doctor^{B | C} & (x | y)");
  EXPECT_EQ(display_guard("\"doctor^{B | C}\" & !a"), "doctor^{B | C} & !a");
}

TEST(AutomatonView, DotMarksAcceptingVisitedAndPlanEdges) {
  automata::Nba nba =
      automata::translate(ltl::Formula::U(ltl::Formula::ap("a"), ltl::Formula::ap("b")));
  ASSERT_EQ(nba.num_states(), 2u);
  AutomatonStyle st;
  st.label = "a \"U\" b";
  st.visited = {true, false};
  for (automata::StateId q = 0; q < 2; ++q)
    for (const automata::NbaEdge& e : nba.out[q]) st.plan_edges.insert({int(q), int(e.dst)});
  std::string d = automaton_dot(nba, st);
  EXPECT_EQ(count(d, "shape=doublecircle"), 1u);
  EXPECT_NE(d.find("id=\"nba_q0\""), std::string::npos);
  EXPECT_NE(d.find("id=\"nba_q1\""), std::string::npos);
  EXPECT_NE(d.find(" visited\""), std::string::npos);
  EXPECT_NE(d.find("class=\"plan\""), std::string::npos);
  EXPECT_NE(d.find("label=\"a \\\"U\\\" b\""), std::string::npos);
}

TEST(Graphviz, RendersSvgWithIdsAndStripsTheProlog) {
  automata::Nba nba = automata::translate(ltl::Formula::G(ltl::Formula::F(ltl::Formula::ap("a"))));
  std::string svg = automaton_svg(nba, {}, "aut");
  EXPECT_EQ(svg.rfind("<svg id=\"aut\" class=\"automaton\"", 0), 0u) << svg.substr(0, 200);
  EXPECT_EQ(svg.find("<?xml"), std::string::npos);
  EXPECT_EQ(svg.find("<!--"), std::string::npos);
  EXPECT_NE(svg.find("id=\"nba_q0\""), std::string::npos);
  EXPECT_NE(svg.find("accepting"), std::string::npos);
}

TEST(Graphviz, PngStartsWithTheSignature) {
  std::string png = run_dot("digraph { a -> b }", "png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST(Graphviz, ErrorsAreClear) {
  EXPECT_THROW(run_dot("digraph {}", "gif"), DotError);
  try {
    run_dot("digraph { a -> }", "svg");
    FAIL() << "no error for a DOT syntax error";
  } catch (const DotError& e) {
    EXPECT_NE(std::string(e.what()).find("'dot' failed"), std::string::npos) << e.what();
  }
  // dot missing from PATH.
  std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
  std::filesystem::path empty = std::filesystem::temp_directory_path() / "vrpc-empty-path";
  std::filesystem::create_directories(empty);
  setenv("PATH", empty.c_str(), 1);
  try {
    run_dot("digraph {}", "svg");
    setenv("PATH", old.c_str(), 1);
    FAIL() << "no error without dot";
  } catch (const DotError& e) {
    setenv("PATH", old.c_str(), 1);
    EXPECT_NE(std::string(e.what()).find("'dot' program of graphviz was not found"),
              std::string::npos)
        << e.what();
  }
}

TEST(WriteReport, WritesIndexAndRefusesAFile) {
  namespace fs = std::filesystem;
  fs::path root = fs::temp_directory_path() / ("vrpc-report-test-" + std::to_string(::getpid()));
  fs::remove_all(root);
  write_report((root / "a" / "b").string(), "<html></html>");
  std::ifstream in(root / "a" / "b" / "index.html");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "<html></html>");
  std::ofstream(root / "file") << "x";
  EXPECT_THROW(write_report((root / "file").string(), "x"), std::runtime_error);
  fs::remove_all(root);
}

}  // namespace
}  // namespace vrpc::report
