// A small SVG line plot (axes, ticks, one or more series), for the
// planner's convergence in reports.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace vrpc::report {

/// One series of a plot.
struct Series {
  std::vector<std::pair<double, double>> points;  ///< (x, y), in x order
  std::string label;                              ///< legend text
  std::string color = "#1f77b4";                  ///< stroke colour
  bool step = true;  ///< drawn as a staircase (a best-so-far value holds until the next point)
};

/// Options of line_plot.
struct PlotOptions {
  std::string id;       ///< element id of the <svg>
  std::string title;    ///< above the plot
  std::string x_label;  ///< under the x axis
  std::string y_label;  ///< beside the y axis
  double width = 520;   ///< pixels
  double height = 300;  ///< pixels
  double x_max = 0;     ///< when larger than the data, the x axis extends to it (a budget)
};

/// "Nice" tick values covering [lo, hi]: about `count` steps of 1, 2 or 5
/// times a power of ten. lo == hi gives a single tick.
std::vector<double> nice_ticks(double lo, double hi, int count = 5);

/// The plot as an inline <svg> element. Every series is a <polyline
/// class="series"> with one <circle class="point"> per data point. Series
/// with no points are skipped; when no series has a point the plot says "no
/// data" and has no polyline. Non-finite values are skipped.
std::string line_plot(const std::vector<Series>& series, const PlotOptions& options);

}  // namespace vrpc::report
