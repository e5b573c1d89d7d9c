// A picture of a map as SVG: solids, regions, terrain, object instances with
// their interaction discs, the start footprint, and optional paths on top —
// for reading a map by eye and for mission reports.
#pragma once

#include <string>
#include <vector>

#include "compiler/world/map.h"

namespace vrpc::world {

/// A polyline drawn over the map (a planned or executed path).
struct SvgPath {
  std::vector<Point> points;      ///< in world coordinates
  std::string color = "#d62728";  ///< any SVG colour
  double width = 0.06;            ///< stroke width, metres
};

/// Options of map_to_svg.
struct SvgOptions {
  double pixels_per_metre = 40;  ///< scale of the picture
  bool labels = true;            ///< write region names and object ids
  std::vector<SvgPath> paths;    ///< drawn last, in order
};

/// The map as a standalone SVG document (y up: the picture is flipped so
/// north is at the top).
std::string map_to_svg(const Map& map, const SvgOptions& options = {});

}  // namespace vrpc::world
