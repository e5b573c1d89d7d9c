#include "compiler/report/map_view.h"

#include <algorithm>
#include <cmath>

#include "compiler/report/html.h"
#include "compiler/world/svg.h"

namespace vrpc::report {

namespace {

std::string view_points(const MapFrame& f, const std::vector<world::Point>& ps) {
  std::string s;
  for (world::Point p : ps) {
    world::Point v = f.to_view(p);
    if (!s.empty()) s += ' ';
    s += num(v.x) + "," + num(v.y);
  }
  return s;
}

std::string common_attrs(const std::string& id, const std::string& cls,
                         const std::string& subgoal) {
  std::string a;
  if (!id.empty()) a += " id=\"" + escape(id) + "\"";
  if (!cls.empty()) a += " class=\"" + escape(cls) + "\"";
  if (!subgoal.empty()) a += " data-subgoal=\"" + escape(subgoal) + "\"";
  return a;
}

std::string title_element(const std::string& t) {
  return t.empty() ? "" : "<title>" + escape(t) + "</title>";
}

}  // namespace

std::string overlay_svg(const MapFrame& f, const MapOverlay& o, const std::string& arrow_id) {
  std::string s = "<g class=\"overlay\">\n";
  for (const OverlayLine& l : o.lines) {
    if (l.points.empty()) continue;
    s += "<polyline" + common_attrs(l.id, l.css_class, l.subgoal) + " points=\"" +
         view_points(f, l.points) + "\" fill=\"none\" stroke=\"" + escape(l.color) +
         "\" stroke-width=\"" + num(l.width) +
         "\" stroke-linejoin=\"round\" stroke-linecap=\"round\" stroke-opacity=\"0.85\"";
    if (l.dashed) s += " stroke-dasharray=\"" + num(3 * l.width) + " " + num(2 * l.width) + "\"";
    if (l.arrow) s += " marker-end=\"url(#" + escape(arrow_id) + ")\"";
    s += ">" + title_element(l.title) + "</polyline>\n";
  }
  for (const OverlayMarker& m : o.markers) {
    world::Point v = f.to_view(m.at);
    s += "<g" + common_attrs(m.id, m.css_class, m.subgoal) + ">" + title_element(m.title);
    std::string fill = " fill=\"" + escape(m.color) + "\" stroke=\"white\" stroke-width=\"0.04\"";
    if (m.shape == "square")
      s += "<rect x=\"" + num(v.x - m.radius) + "\" y=\"" + num(v.y - m.radius) + "\" width=\"" +
           num(2 * m.radius) + "\" height=\"" + num(2 * m.radius) + "\"" + fill + "/>";
    else if (m.shape == "diamond")
      s += "<polygon points=\"" + num(v.x) + "," + num(v.y - m.radius) + " " + num(v.x + m.radius) +
           "," + num(v.y) + " " + num(v.x) + "," + num(v.y + m.radius) + " " + num(v.x - m.radius) +
           "," + num(v.y) + "\"" + fill + "/>";
    else
      s += "<circle cx=\"" + num(v.x) + "\" cy=\"" + num(v.y) + "\" r=\"" + num(m.radius) + "\"" +
           fill + "/>";
    if (!m.label.empty())
      s += "<text x=\"" + num(v.x) + "\" y=\"" + num(v.y + 0.4 * m.radius) +
           "\" font-family=\"sans-serif\" font-size=\"" +
           num(1.1 * m.radius * std::min(1.0, 2.0 / static_cast<double>(m.label.size()))) +
           "\" font-weight=\"bold\" fill=\"white\" text-anchor=\"middle\">" + escape(m.label) +
           "</text>";
    s += "</g>\n";
  }
  return s + "</g>\n";
}

std::string map_view_svg(const world::Map& map, const MapOverlay& overlay, const std::string& id) {
  world::SvgOptions opts;
  std::string base = world::map_to_svg(map, opts);
  MapFrame frame{map.bounds};
  // Root: an id, and no XML namespace needed inline (kept, harmless).
  std::size_t open = base.find("<svg ");
  std::size_t close = base.rfind("</svg>");
  if (open == std::string::npos || close == std::string::npos) return base;  // not expected
  std::string defs =
      "<defs><marker id=\"" + escape(id) +
      "-arrow\" viewBox=\"0 0 10 10\" refX=\"7\" refY=\"5\" markerWidth=\"4\" "
      "markerHeight=\"4\" orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" "
      "fill=\"#333\"/></marker></defs>\n";
  return base.substr(0, open) + "<svg id=\"" + escape(id) + "\" class=\"map\" " +
         base.substr(open + 5, close - open - 5) + defs +
         overlay_svg(frame, overlay, id + "-arrow") + base.substr(close);
}

}  // namespace vrpc::report
