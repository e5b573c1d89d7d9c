#include "runtime/backends/object_appearance.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vrpc::backends {
namespace {

using Rgb = std::array<double, 3>;

AppearanceGeom geom(AppearanceGeom::Type t, std::array<double, 3> size, std::array<double, 3> pos,
                    Rgb c, std::string slot, std::array<double, 3> euler = {0, 0, 0}) {
  AppearanceGeom g;
  g.type = t;
  g.size = size;
  g.pos = pos;
  g.euler = euler;
  g.rgba = {c[0], c[1], c[2], 1};
  g.slot = std::move(slot);
  return g;
}

/// Colours of a person: shirt (and sleeves), trousers, an optional long coat or
/// gown over both, an optional cap.
struct PersonLook {
  Rgb shirt, trousers;
  bool coat = false, gown = false, cap = false;
  Rgb over{1, 1, 1};
  Rgb cap_colour{1, 1, 1};
};

PersonLook person_look(const std::string& c) {
  PersonLook l;
  if (c == "nurse") {
    l.shirt = {0.45, 0.72, 0.92};
    l.trousers = {0.45, 0.72, 0.92};
    l.cap = true;
    l.cap_colour = {0.97, 0.97, 0.97};
  } else if (c == "doctor") {
    l.shirt = {0.95, 0.95, 0.95};
    l.trousers = {0.2, 0.22, 0.28};
    l.coat = true;
    l.over = {0.96, 0.96, 0.96};
  } else if (c == "patient") {
    l.shirt = {0.62, 0.85, 0.62};
    l.trousers = {0.87, 0.7, 0.58};  // bare legs under the gown
    l.gown = true;
    l.over = {0.62, 0.85, 0.62};
  } else if (c == "human") {
    l.shirt = {0.85, 0.12, 0.12};
    l.trousers = {0.15, 0.22, 0.5};
  } else {  // person, visitor, staff
    l.shirt = {0.95, 0.8, 0.1};
    l.trousers = {0.6, 0.52, 0.35};
  }
  return l;
}

std::vector<AppearanceGeom> person(const std::string& c, const Shape& shape) {
  using T = AppearanceGeom;
  const double s = shape.height / 1.7;               // height scale
  const double w = std::min(1.0, shape.radius / 0.22);  // width scale
  const PersonLook l = person_look(c);
  const Rgb skin{0.87, 0.7, 0.58}, hair{0.2, 0.14, 0.1}, shoe{0.1, 0.1, 0.1};
  std::vector<AppearanceGeom> g;
  for (double y : {-0.09 * w, 0.09 * w}) {
    g.push_back(geom(T::kCapsule, {0.065 * w, 0.36 * s, 0}, {0, y, 0.45 * s}, l.trousers,
                     l.gown ? "skin" : "trousers"));
    g.push_back(geom(T::kBox, {0.12 * w, 0.05 * w, 0.03 * s}, {0.04 * w, y, 0.03 * s}, shoe, "shoe"));
  }
  g.push_back(geom(T::kBox, {0.11 * w, 0.19 * w, 0.3 * s}, {0, 0, 1.12 * s}, l.shirt, "shirt"));
  for (double y : {-0.25 * w, 0.25 * w})
    g.push_back(geom(T::kCapsule, {0.05 * w, 0.26 * s, 0}, {0.03 * w, y, 1.13 * s}, l.shirt,
                     l.coat ? "coat" : "shirt", {0, 0.12, 0}));
  if (l.coat)
    g.push_back(geom(T::kBox, {0.13 * w, 0.21 * w, 0.44 * s}, {0, 0, 0.98 * s}, l.over, "coat"));
  if (l.gown)
    g.push_back(geom(T::kCylinder, {0.2 * w, 0.5 * s, 0}, {0, 0, 0.92 * s}, l.over, "gown"));
  g.push_back(geom(T::kCapsule, {0.045 * w, 0.04 * s, 0}, {0, 0, 1.45 * s}, skin, "skin"));
  g.push_back(geom(T::kSphere, {0.1 * w, 0, 0}, {0.01 * w, 0, 1.57 * s}, skin, "skin"));
  g.push_back(geom(T::kEllipsoid, {0.1 * w, 0.1 * w, 0.06 * s}, {-0.02 * w, 0, 1.63 * s}, hair,
                   "hair"));
  if (l.cap)
    g.push_back(
        geom(T::kCylinder, {0.085 * w, 0.03 * s, 0}, {0, 0, 1.67 * s}, l.cap_colour, "cap"));
  return g;
}

}  // namespace

std::vector<AppearanceGeom> object_appearance(const std::string& c, const Shape& shape,
                                              const std::array<std::uint8_t, 3>& colour) {
  using T = AppearanceGeom;
  if (is_person_class(c)) return person(c, shape);
  const Rgb own{colour[0] / 255.0, colour[1] / 255.0, colour[2] / 255.0};
  const double h = shape.height;
  std::vector<AppearanceGeom> g;
  if ((c == "can" || c == "trash_can") && shape.kind == Shape::kCylinder) {
    const double r = shape.radius;
    // A bin: tapered look from a body and a darker rim and lid, a foot ring.
    g.push_back(geom(T::kCylinder, {r * 0.94, h * 0.45, 0}, {0, 0, h * 0.47}, own, "main"));
    g.push_back(geom(T::kCylinder, {r, h * 0.04, 0}, {0, 0, h * 0.95}, {0.15, 0.15, 0.17}, "lid"));
    g.push_back(geom(T::kCylinder, {r * 0.5, h * 0.02, 0}, {0, 0, h * 1.0}, {0.15, 0.15, 0.17},
                     "lid"));
    g.push_back(
        geom(T::kCylinder, {r * 0.96, h * 0.03, 0}, {0, 0, h * 0.03}, {0.15, 0.15, 0.17}, "lid"));
    return g;
  }
  if ((c == "water" || c == "bottle") && shape.kind == Shape::kCylinder) {
    const double r = shape.radius;
    g.push_back(geom(T::kCylinder, {r, h * 0.36, 0}, {0, 0, h * 0.36}, {0.3, 0.6, 0.95}, "main"));
    g.push_back(geom(T::kCylinder, {r * 1.02, h * 0.08, 0}, {0, 0, h * 0.45}, {0.95, 0.95, 0.95},
                     "label"));
    g.push_back(geom(T::kCylinder, {r * 0.6, h * 0.1, 0}, {0, 0, h * 0.8}, {0.3, 0.6, 0.95},
                     "main"));
    g.push_back(geom(T::kCylinder, {r * 0.45, h * 0.05, 0}, {0, 0, h * 0.95}, {0.05, 0.2, 0.75},
                     "cap"));
    return g;
  }
  if (c == "bag" && shape.kind == Shape::kBox) {
    const double sx = shape.size_x / 2, sy = shape.size_y / 2, sz = h / 2;
    // A school bag standing up, its back (straps) toward −y, its pocket toward +y.
    const Rgb main{0.55, 0.15, 0.6}, trim{0.2, 0.05, 0.25};
    g.push_back(geom(T::kBox, {sx, sy, sz * 0.92}, {0, 0, sz * 0.92}, main, "main"));
    g.push_back(geom(T::kEllipsoid, {sx, sy, sz * 0.2}, {0, 0, h * 0.9}, main, "main"));
    g.push_back(geom(T::kBox, {sx * 0.7, sy * 0.3, sz * 0.35}, {0, sy * 1.2, sz * 0.6}, trim,
                     "trim"));
    for (double x : {-0.5 * sx, 0.5 * sx})
      g.push_back(geom(T::kBox, {0.025, 0.012, sz * 0.8}, {x, -sy * 1.06, sz}, trim, "trim"));
    g.push_back(geom(T::kCapsule, {0.012, sx * 0.4, 0}, {0, 0, h * 1.02}, trim, "trim",
                     {0, 1.5708, 0}));
    return g;
  }
  if (shape.kind == Shape::kBox)
    g.push_back(geom(T::kBox, {shape.size_x / 2, shape.size_y / 2, h / 2}, {0, 0, h / 2}, own,
                     "main", {0, 0, shape.yaw}));
  else
    g.push_back(geom(T::kCylinder, {shape.radius, h / 2, 0}, {0, 0, h / 2}, own, "main"));
  return g;
}

std::string object_body_mjcf(const std::string& name, const std::vector<AppearanceGeom>& geoms,
                             double x, double y, double z, int group) {
  static const char* kType[] = {"box", "cylinder", "capsule", "sphere", "ellipsoid"};
  std::ostringstream os;
  os.precision(6);
  os << "    <body name=\"" << name << "\" mocap=\"true\" pos=\"" << x << " " << y << " " << z
     << "\">\n";
  int k = 0;
  for (const AppearanceGeom& g : geoms) {
    os << "      <geom name=\"" << name << "/" << g.slot << "/" << k++ << "\" type=\""
       << kType[g.type] << "\" size=\"" << g.size[0] << " " << g.size[1] << " " << g.size[2]
       << "\" pos=\"" << g.pos[0] << " " << g.pos[1] << " " << g.pos[2] << "\" euler=\""
       << g.euler[0] << " " << g.euler[1] << " " << g.euler[2] << "\" rgba=\"" << g.rgba[0] << " "
       << g.rgba[1] << " " << g.rgba[2] << " " << g.rgba[3]
       << "\" contype=\"0\" conaffinity=\"0\" group=\"" << group << "\" mass=\"0\"/>\n";
  }
  os << "    </body>\n";
  return os.str();
}

}  // namespace vrpc::backends
