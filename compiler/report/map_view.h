// The map of a report: world::map_to_svg's picture with overlays drawn on
// top in the same frame (planned lasso, subgoals, executed trajectory,
// decision markers, perceived instances), every overlay element carrying
// an id or class the page's script and the browser test can find.
#pragma once

#include <string>
#include <vector>

#include "compiler/world/map.h"

namespace vrpc::report {

/// World coordinates (metres, y up) to the picture's viewBox coordinates
/// (metres, y down), the same frame world::map_to_svg draws in: the bounds
/// plus a margin on every side, north at the top.
struct MapFrame {
  world::Box2 bounds;   ///< the map's bounds
  double margin = 0.5;  ///< metres around the bounds (map_to_svg's margin)

  /// The viewBox point of world point `p`.
  world::Point to_view(world::Point p) const {
    return {margin + p.x - bounds.min.x, margin + bounds.max.y - p.y};
  }
  /// viewBox width and height.
  double view_width() const { return bounds.width() + 2 * margin; }
  double view_height() const { return bounds.height() + 2 * margin; }
};

/// A polyline over the map.
struct OverlayLine {
  std::vector<world::Point> points;  ///< world coordinates
  std::string id;                    ///< element id (may be empty)
  std::string css_class;             ///< class attribute (layer toggles use it)
  std::string color = "#d62728";     ///< stroke colour
  double width = 0.08;               ///< stroke width, metres
  bool dashed = false;               ///< dashed stroke
  bool arrow = true;                 ///< arrowhead at the end
  std::string title;                 ///< hover text (<title>), may be empty
  std::string subgoal;               ///< data-subgoal key for hover linking, may be empty
};

/// A point marker with an optional short label inside (a subgoal number).
struct OverlayMarker {
  world::Point at;                ///< world coordinates
  std::string label;              ///< drawn centred on the marker (short), may be empty
  std::string id;                 ///< element id (may be empty)
  std::string css_class;          ///< class attribute
  std::string color = "#1f3a93";  ///< fill colour
  double radius = 0.25;           ///< metres
  std::string shape = "circle";   ///< "circle", "square" or "diamond"
  std::string title;              ///< hover text (<title>), may be empty
  std::string subgoal;            ///< data-subgoal key, may be empty
};

/// Everything drawn over the map, lines first, then markers.
struct MapOverlay {
  std::vector<OverlayLine> lines;      ///< in drawing order
  std::vector<OverlayMarker> markers;  ///< in drawing order
};

/// The map picture with `overlay` on top, as an inline <svg> element with
/// id `id` (for embedding in HTML; no XML prolog). Scale: 40 px per metre
/// (the page's CSS shrinks it to fit).
std::string map_view_svg(const world::Map& map, const MapOverlay& overlay,
                         const std::string& id = "map");

/// The overlay alone as SVG elements in `frame`'s viewBox coordinates (what
/// map_view_svg inserts; exposed for tests). Arrowheads refer to the
/// <marker> with id `arrow_id`.
std::string overlay_svg(const MapFrame& frame, const MapOverlay& overlay,
                        const std::string& arrow_id = "arrow");

}  // namespace vrpc::report
