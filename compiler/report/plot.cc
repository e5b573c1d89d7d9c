#include "compiler/report/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "compiler/report/html.h"

namespace vrpc::report {

namespace {

std::string tick_text(double v, double step) {
  char buf[32];
  int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  if (std::fabs(v) >= 1e5)
    std::snprintf(buf, sizeof buf, "%.0e", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 6), v);
  std::string s = buf;
  return s == "-0" ? "0" : s;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo)) return {lo};
  double raw = (hi - lo) / std::max(count, 1);
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    t.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

std::string line_plot(const std::vector<Series>& series, const PlotOptions& o) {
  const double left = 64, right = 16, top = o.title.empty() ? 16 : 30, bottom = 46;
  const double pw = o.width - left - right, ph = o.height - top - bottom;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  bool any = false;
  for (const Series& s : series)
    for (auto [x, y] : s.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      any = true;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\"";
  if (!o.id.empty()) s += " id=\"" + escape(o.id) + "\"";
  s += " class=\"plot\" width=\"" + num(o.width) + "\" height=\"" + num(o.height) +
       "\" viewBox=\"0 0 " + num(o.width) + " " + num(o.height) +
       "\" font-family=\"sans-serif\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!o.title.empty())
    s += "<text x=\"" + num(o.width / 2) + "\" y=\"18\" font-size=\"13\" text-anchor=\"middle\">" +
         escape(o.title) + "</text>\n";
  auto frame = [&] {
    s += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(pw) +
         "\" height=\"" + num(ph) + "\" fill=\"none\" stroke=\"#999\"/>\n";
    s += "<text x=\"" + num(left + pw / 2) + "\" y=\"" + num(o.height - 8) +
         "\" font-size=\"12\" text-anchor=\"middle\">" + escape(o.x_label) + "</text>\n";
    s += "<text transform=\"translate(14," + num(top + ph / 2) +
         ") rotate(-90)\" font-size=\"12\" text-anchor=\"middle\">" + escape(o.y_label) +
         "</text>\n";
  };
  if (!any) {
    frame();
    s += "<text class=\"no-data\" x=\"" + num(left + pw / 2) + "\" y=\"" + num(top + ph / 2) +
         "\" font-size=\"13\" fill=\"#888\" text-anchor=\"middle\">no data</text>\n</svg>\n";
    return s;
  }
  x1 = std::max(x1, o.x_max);
  if (x0 > 0 && x0 < 0.2 * x1) x0 = 0;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  double pad = (y1 - y0) * 0.08;
  if (pad < 1e-12) pad = std::max(std::fabs(y0) * 0.05, 0.5);
  y0 -= pad, y1 += pad;
  auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return top + (y1 - y) / (y1 - y0) * ph; };
  std::vector<double> xt = nice_ticks(x0, x1), yt = nice_ticks(y0, y1);
  double xs = xt.size() > 1 ? xt[1] - xt[0] : 1, ys = yt.size() > 1 ? yt[1] - yt[0] : 1;
  s += "<g class=\"axes\" font-size=\"11\" fill=\"#444\">\n";
  for (double t : xt)
    s += "<line x1=\"" + num(X(t)) + "\" x2=\"" + num(X(t)) + "\" y1=\"" + num(top) + "\" y2=\"" +
         num(top + ph) + "\" stroke=\"#eee\"/><text x=\"" + num(X(t)) + "\" y=\"" +
         num(top + ph + 15) + "\" text-anchor=\"middle\">" + tick_text(t, xs) + "</text>\n";
  for (double t : yt)
    s += "<line x1=\"" + num(left) + "\" x2=\"" + num(left + pw) + "\" y1=\"" + num(Y(t)) +
         "\" y2=\"" + num(Y(t)) + "\" stroke=\"#eee\"/><text x=\"" + num(left - 5) + "\" y=\"" +
         num(Y(t) + 4) + "\" text-anchor=\"end\">" + tick_text(t, ys) + "</text>\n";
  s += "</g>\n";
  frame();
  double legend_y = top + 14;
  for (const Series& se : series) {
    std::string pts, dots;
    double prev_y = 0;
    bool first = true;
    for (auto [x, y] : se.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      if (se.step && !first) pts += num(X(x)) + "," + num(Y(prev_y)) + " ";
      pts += num(X(x)) + "," + num(Y(y)) + " ";
      dots += "<circle class=\"point\" cx=\"" + num(X(x)) + "\" cy=\"" + num(Y(y)) +
              "\" r=\"2.5\" fill=\"" + escape(se.color) + "\"><title>" + escape(se.label) + ": " +
              tick_text(x, xs / 100) + ", " + tick_text(y, ys / 100) + "</title></circle>\n";
      prev_y = y, first = false;
    }
    if (first) continue;
    if (se.step && o.x_max > 0) pts += num(X(x1)) + "," + num(Y(prev_y));
    s += "<polyline class=\"series\" points=\"" + pts + "\" fill=\"none\" stroke=\"" +
         escape(se.color) + "\" stroke-width=\"1.8\"/>\n" + dots;
    if (!se.label.empty()) {
      s += "<text x=\"" + num(left + pw - 8) + "\" y=\"" + num(legend_y) +
           "\" font-size=\"11\" text-anchor=\"end\" fill=\"" + escape(se.color) + "\">" +
           escape(se.label) + "</text>\n";
      legend_y += 14;
    }
  }
  return s + "</svg>\n";
}

}  // namespace vrpc::report
