#include "compiler/world/svg.h"

#include <cstdio>
#include <sstream>

namespace vrpc::world {
namespace {

const char* kRegionColors[] = {"#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd",
                               "#8c564b", "#e377c2", "#17becf", "#bcbd22"};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string points(const std::vector<Point>& ps) {
  std::string s;
  for (Point p : ps) s += num(p.x) + "," + num(p.y) + " ";
  return s;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string map_to_svg(const Map& map, const SvgOptions& o) {
  const Box2& b = map.bounds;
  double margin = 0.5, k = o.pixels_per_metre;
  double w = b.width() + 2 * margin, h = b.height() + 2 * margin;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(w * k) << "\" height=\""
    << num(h * k) << "\" viewBox=\"0 0 " << num(w) << ' ' << num(h) << "\">\n";
  s << "<title>" << escape(map.name) << "</title>\n";
  s << "<rect x=\"0\" y=\"0\" width=\"" << num(w) << "\" height=\"" << num(h)
    << "\" fill=\"white\"/>\n";
  // World y up: translate the bounds' corner, flip y.
  s << "<g transform=\"translate(" << num(margin - b.min.x) << ',' << num(margin + b.max.y)
    << ") scale(1,-1)\">\n";
  s << "<rect x=\"" << num(b.min.x) << "\" y=\"" << num(b.min.y) << "\" width=\"" << num(b.width())
    << "\" height=\"" << num(b.height())
    << "\" fill=\"#fafafa\" stroke=\"#999\" stroke-width=\"0.02\" stroke-dasharray=\"0.1\"/>\n";
  for (std::size_t i = 0; i < map.regions.size(); ++i)
    s << "<polygon points=\"" << points(map.regions[i].polygon) << "\" fill=\""
      << kRegionColors[i % 8] << "\" fill-opacity=\"0.12\" stroke=\"" << kRegionColors[i % 8]
      << "\" stroke-width=\"0.03\"/>\n";
  for (const TerrainArea& t : map.terrain)
    s << "<polygon points=\"" << points(t.polygon)
      << "\" fill=\"#f4d03f\" fill-opacity=\"0.5\" stroke=\"#b7950b\" stroke-width=\"0.03\"/>\n";
  if (map.occupancy) {
    const OccupancyGrid& g = *map.occupancy;
    for (int row = 0; row < g.height; ++row)
      for (int col = 0; col < g.width;) {
        if (!g.blocked(col, row)) {
          ++col;
          continue;
        }
        int c0 = col;
        while (col < g.width && g.blocked(col, row)) ++col;
        s << "<rect x=\"" << num(g.origin.x + c0 * g.resolution) << "\" y=\""
          << num(g.origin.y + row * g.resolution) << "\" width=\"" << num((col - c0) * g.resolution)
          << "\" height=\"" << num(g.resolution) << "\" fill=\""
          << (g.at(c0, row) == OccupancyGrid::kOccupied ? "#333" : "#bbb") << "\"/>\n";
      }
  }
  for (const Wall& wl : map.walls)
    s << "<polygon points=\"" << points(wl.polygon) << "\" fill=\"#222\"/>\n";
  for (const Obstacle& ob : map.obstacles)
    s << "<polygon points=\"" << points(ob.polygon) << "\" fill=\"#777\"/>\n";
  for (const ObjectInstance& ob : map.objects) {
    s << "<circle cx=\"" << num(ob.position.x) << "\" cy=\"" << num(ob.position.y) << "\" r=\""
      << num(ob.radius) << "\" fill=\"#c0392b\" fill-opacity=\"0.08\" stroke=\"#c0392b\" "
      << "stroke-width=\"0.02\" stroke-dasharray=\"0.08\"/>\n";
    s << "<circle cx=\"" << num(ob.position.x) << "\" cy=\"" << num(ob.position.y)
      << "\" r=\"0.12\" fill=\"" << (ob.movable ? "#c0392b" : "#7b241c") << "\"/>\n";
  }
  const Pose2& st = map.robot.start;
  s << "<circle cx=\"" << num(st.x) << "\" cy=\"" << num(st.y) << "\" r=\""
    << num(map.robot.footprint_radius)
    << "\" fill=\"none\" stroke=\"#117a65\" stroke-width=\"0.04\"/>\n";
  for (const SvgPath& p : o.paths)
    s << "<polyline points=\"" << points(p.points) << "\" fill=\"none\" stroke=\""
      << escape(p.color) << "\" stroke-width=\"" << num(p.width) << "\"/>\n";
  s << "</g>\n";
  if (o.labels) {
    // Text outside the flipped group so it reads upright.
    auto text = [&](Point p, const std::string& t, double size, const char* color) {
      s << "<text x=\"" << num(margin + p.x - b.min.x) << "\" y=\"" << num(margin + b.max.y - p.y)
        << "\" font-family=\"sans-serif\" font-size=\"" << num(size) << "\" fill=\"" << color
        << "\" text-anchor=\"middle\">" << escape(t) << "</text>\n";
    };
    for (std::size_t i = 0; i < map.regions.size(); ++i) {
      Box2 bb = bounding_box(map.regions[i].polygon);
      text({(bb.min.x + bb.max.x) / 2, bb.max.y - 0.7}, map.regions[i].name, 0.6,
           kRegionColors[i % 8]);
    }
    for (const TerrainArea& t : map.terrain) {
      Box2 bb = bounding_box(t.polygon);
      text({(bb.min.x + bb.max.x) / 2, (bb.min.y + bb.max.y) / 2}, t.name, 0.3, "#7d6608");
    }
    for (const ObjectInstance& ob : map.objects)
      text({ob.position.x, ob.position.y + 0.2}, ob.object_class + " " + ob.id, 0.25, "#7b241c");
    text({st.x, st.y + map.robot.footprint_radius + 0.1},
         map.robot.start_name.empty() ? "start" : map.robot.start_name, 0.25, "#117a65");
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace vrpc::world
