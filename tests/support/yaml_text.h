// Numbers and points as the generators write them into YAML: metres rounded
// to the millimetre, without trailing zeros (12, 12.3, 12.345), so the text
// is exact and the same on every platform.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "compiler/world/geometry.h"

namespace vrpc::gen {

/// A length of `v` millimetres written in metres ("12.345", "-0.5", "3").
inline std::string fmt_mm(long long v) {
  char buf[32];
  const char* sign = v < 0 ? "-" : "";
  long long a = v < 0 ? -v : v, whole = a / 1000, frac = a % 1000;
  if (frac == 0)
    std::snprintf(buf, sizeof buf, "%s%lld", sign, whole);
  else if (frac % 100 == 0)
    std::snprintf(buf, sizeof buf, "%s%lld.%01lld", sign, whole, frac / 100);
  else if (frac % 10 == 0)
    std::snprintf(buf, sizeof buf, "%s%lld.%02lld", sign, whole, frac / 10);
  else
    std::snprintf(buf, sizeof buf, "%s%lld.%03lld", sign, whole, frac);
  return buf;
}

/// A value in metres (or seconds, radians) rounded to a thousandth.
inline std::string fmt(double v) {
  return fmt_mm(std::llround(v * 1000));
}

/// "[x, y]".
inline std::string fmt_point(world::Point p) {
  return "[" + fmt(p.x) + ", " + fmt(p.y) + "]";
}

/// "[[x, y], [x, y], ...]".
inline std::string fmt_polygon(const world::Polygon& poly) {
  std::string s = "[";
  for (std::size_t i = 0; i < poly.size(); ++i) s += (i ? ", " : "") + fmt_point(poly[i]);
  return s + "]";
}

}  // namespace vrpc::gen
