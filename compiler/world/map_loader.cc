#include "compiler/world/map_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "compiler/world/map_check.h"
#include "compiler/world/pgm.h"
#include "compiler/world/yaml_reader.h"

namespace vrpc::world {
namespace {

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

/// Words of the mission language that cannot name a region or class.
bool is_ltl_keyword(const std::string& s) {
  static const std::set<std::string> kw = {"G", "F",    "X",     "U",   "R",  "W",
                                           "M", "true", "false", "xor", "tt", "ff"};
  return kw.count(s) > 0;
}

/// The map-specific reading on top of the typed readers.
class Loader : private YamlReader {
 public:
  Loader(std::shared_ptr<const SourceFile> file, const MapLoadOptions& opts)
      : YamlReader(std::move(file)), opts_(opts) {}

  MapParse run();

 private:
  MapParse run_unguarded();
  std::optional<std::string> prop_name(const YAML::Node& n, const std::string& what);

  // ---- sections ----
  bool header(const Fields& top);
  void bounds(const Field& f);
  void walls(const Field& f, double thickness);
  void obstacles(const Field& f);
  void occupancy(const Field& f);
  void regions(const Field& f);
  void objects(const Field& f);
  void classes(const Field& f);
  void terrain(const Field& f);
  void robot(const Field& f);
  void start(const Field& f);

  MapLoadOptions opts_;
  Map map_;
};

std::optional<std::string> Loader::prop_name(const YAML::Node& n, const std::string& what) {
  std::optional<std::string> s = string(n, what);
  if (!s) return s;
  if (!is_identifier(*s)) {
    error(n, what + " '" + *s +
                 "' is not a name the mission language can use (letters, digits, _; not "
                 "starting with a digit)");
    return std::nullopt;
  }
  if (is_ltl_keyword(*s)) {
    error(n, what + " '" + *s + "' is an operator or constant of the mission language");
    return std::nullopt;
  }
  return s;
}

MapParse Loader::run() {
  try {
    return run_unguarded();
  } catch (const YAML::Exception& e) {
    // yaml-cpp throws for node shapes the readers did not foresee; report it
    // where it happened rather than crash.
    MapParse out;
    out.diags = std::move(diags_);
    out.diags.error(file_, Span{offset(e.mark), offset(e.mark)}, "cannot read the map: " + e.msg);
    return out;
  }
}

MapParse Loader::run_unguarded() {
  MapParse out;
  std::optional<YAML::Node> doc =
      load_document("map", kMapFormatName, "'format', 'version', 'bounds' and 'start'");
  if (!doc) {
    out.diags = std::move(diags_);
    return out;
  }
  YAML::Node root = *doc;
  map_.source = file_;
  std::optional<Fields> top =
      fields(root, "the map",
             {"format", "version", "name", "bounds", "wall_thickness", "walls", "obstacles",
              "occupancy", "regions", "objects", "classes", "terrain", "robot", "start"});
  if (top) {
    if (header(*top)) {
      double thickness = 0.15;
      if (const Field* f = top->get("wall_thickness"))
        thickness = positive(f->value, "wall_thickness").value_or(thickness);
      if (const Field* f = require(*top, "bounds", "the map")) bounds(*f);
      if (const Field* f = top->get("walls")) walls(*f, thickness);
      if (const Field* f = top->get("obstacles")) obstacles(*f);
      if (const Field* f = top->get("occupancy")) occupancy(*f);
      if (const Field* f = top->get("regions")) regions(*f);
      if (const Field* f = top->get("objects")) objects(*f);
      if (const Field* f = top->get("classes")) classes(*f);
      if (const Field* f = top->get("terrain")) terrain(*f);
      if (const Field* f = top->get("robot")) robot(*f);
      if (const Field* f = require(*top, "start", "the map")) start(*f);
    }
  }
  if (!diags_.has_errors() && opts_.geometric_checks) {
    check_map_geometry(map_, diags_);
    if (!diags_.has_errors() && opts_.connectivity_checks) check_map_connectivity(map_, diags_);
  }
  if (!diags_.has_errors()) out.map = std::move(map_);
  out.diags = std::move(diags_);
  return out;
}

bool Loader::header(const Fields& top) {
  std::size_t before = diags_.error_count();
  const Field* f = require(top, "format", "the map");
  if (f) string(f->value, "format");  // a scalar other than kMapFormatName: load_document
  const Field* v = require(top, "version", "the map");
  if (v) {
    std::optional<long> n = integer(v->value, "version");
    if (n && *n != kMapFormatVersion)
      error(v->value, "map format version " + std::to_string(*n) +
                          " is not supported; this vrpc "
                          "reads version " +
                          std::to_string(kMapFormatVersion));
    if (n) map_.version = static_cast<int>(*n);
  }
  if (const Field* n = top.get("name")) map_.name = string(n->value, "name").value_or("");
  // Without a known format and version, the rest of the file means nothing.
  return diags_.error_count() == before;
}

void Loader::bounds(const Field& f) {
  std::optional<Fields> fs = fields(f.value, "bounds", {"min", "max"});
  if (!fs) return;
  const Field* lo = require(*fs, "min", "bounds");
  const Field* hi = require(*fs, "max", "bounds");
  if (!lo || !hi) return;
  std::optional<Point> a = point(lo->value, "bounds min"), b = point(hi->value, "bounds max");
  if (!a || !b) return;
  if (!(a->x < b->x && a->y < b->y)) {
    error(hi->value, "bounds max (" + format_number(b->x) + ", " + format_number(b->y) +
                         ") must be above and right of min (" + format_number(a->x) + ", " +
                         format_number(a->y) + ")");
    return;
  }
  map_.bounds = {*a, *b};
}

void Loader::walls(const Field& f, double thickness) {
  if (!sequence(f.value, "walls")) return;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    const YAML::Node& w = f.value[i];
    std::string what = "wall " + std::to_string(i + 1);
    std::optional<Fields> fs = fields(w, what, {"line", "polygon", "thickness"});
    if (!fs) continue;
    const Field* line = fs->get("line");
    const Field* poly = fs->get("polygon");
    if ((line != nullptr) == (poly != nullptr)) {
      error(w, what + " needs exactly one of 'line' (a polyline with a thickness) or 'polygon'");
      continue;
    }
    if (poly) {
      if (fs->get("thickness"))
        error(fs->get("thickness")->key_node, what + ": 'thickness' applies to a 'line' wall only");
      if (std::optional<Polygon> p = polygon(poly->value, what))
        map_.walls.push_back({*p, span(w)});
      continue;
    }
    double t = thickness;
    if (const Field* tf = fs->get("thickness")) {
      std::optional<double> v = positive(tf->value, what + " thickness");
      if (!v) continue;
      t = *v;
    }
    if (!line->value.IsSequence() || line->value.size() < 2) {
      error(line->value, what + " line must be a list of at least 2 points [x, y]");
      continue;
    }
    std::vector<Point> pts;
    bool ok = true;
    for (std::size_t k = 0; k < line->value.size() && ok; ++k) {
      std::optional<Point> p = point(line->value[k], what + " point");
      if (!p)
        ok = false;
      else if (!pts.empty() && pts.back() == *p) {
        error(line->value[k], what + " line repeats point (" + format_number(p->x) + ", " +
                                  format_number(p->y) + ")");
        ok = false;
      } else {
        pts.push_back(*p);
      }
    }
    if (!ok) continue;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k)
      map_.walls.push_back({thick_segment(pts[k], pts[k + 1], t / 2), span(w)});
  }
}

void Loader::obstacles(const Field& f) {
  if (!sequence(f.value, "obstacles")) return;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    const YAML::Node& o = f.value[i];
    std::optional<Fields> fs = fields(o, "obstacle " + std::to_string(i + 1), {"name", "polygon"});
    if (!fs) continue;
    Obstacle ob;
    if (const Field* n = fs->get("name")) ob.name = string(n->value, "obstacle name").value_or("");
    std::string what =
        ob.name.empty() ? "obstacle " + std::to_string(i + 1) : "obstacle '" + ob.name + "'";
    const Field* p = require(*fs, "polygon", what);
    if (!p) continue;
    std::optional<Polygon> poly = polygon(p->value, what);
    if (!poly) continue;
    ob.polygon = *poly;
    ob.span = span(fs->get("name") ? fs->get("name")->value : o);
    map_.obstacles.push_back(std::move(ob));
  }
}

void Loader::occupancy(const Field& f) {
  std::optional<Fields> fs = fields(f.value, "occupancy",
                                    {"image", "resolution", "origin", "negate", "occupied_thresh",
                                     "free_thresh", "unknown", "mode"});
  if (!fs) return;
  OccupancyGrid g;
  g.span = span(f.key_node);
  const Field* img = require(*fs, "image", "occupancy");
  const Field* res = require(*fs, "resolution", "occupancy");
  const Field* org = require(*fs, "origin", "occupancy");
  if (!img || !res || !org) return;
  std::optional<std::string> path = string(img->value, "occupancy image");
  std::optional<double> r = positive(res->value, "occupancy resolution");
  bool ok = path && r;
  std::optional<std::vector<double>> o;
  if (!org->value.IsSequence() || (org->value.size() != 2 && org->value.size() != 3)) {
    error(org->value, "occupancy origin must be [x, y] or [x, y, yaw]");
    ok = false;
  } else {
    o = numbers(org->value, "occupancy origin", org->value.size(), "[x, y] or [x, y, yaw]");
    if (!o)
      ok = false;
    else if (o->size() == 3 && (*o)[2] != 0) {
      error(org->value[2], "occupancy origin yaw " + org->value[2].Scalar() +
                               " is not supported; rotate the image so that yaw is 0");
      ok = false;
    }
  }
  double occ = 0.65, fr = 0.196;
  bool negate = false;
  if (const Field* x = fs->get("occupied_thresh")) {
    std::optional<double> v = number(x->value, "occupied_thresh");
    if (v)
      occ = *v;
    else
      ok = false;
  }
  if (const Field* x = fs->get("free_thresh")) {
    std::optional<double> v = number(x->value, "free_thresh");
    if (v)
      fr = *v;
    else
      ok = false;
  }
  if (!(0 <= fr && fr < occ && occ <= 1)) {
    const Field* at = fs->get("free_thresh") ? fs->get("free_thresh") : fs->get("occupied_thresh");
    error(at ? at->value : f.value,
          "occupancy thresholds need 0 <= free_thresh < occupied_thresh <= 1; got free_thresh " +
              format_number(fr) + ", occupied_thresh " + format_number(occ));
    ok = false;
  }
  if (const Field* x = fs->get("negate")) {
    const std::string& s = x->value.IsScalar() ? x->value.Scalar() : "";
    if (s == "0" || s == "false") {
      negate = false;
    } else if (s == "1" || s == "true") {
      negate = true;
    } else {
      error(x->value, "occupancy negate must be 0 or 1");
      ok = false;
    }
  }
  if (const Field* x = fs->get("mode")) {
    std::optional<std::string> m = string(x->value, "occupancy mode");
    if (m && *m != "trinary") {
      error(x->value, "occupancy mode '" + *m + "' is not supported; vrpc reads 'trinary' maps");
      ok = false;
    }
  }
  if (const Field* x = fs->get("unknown")) {
    std::optional<std::string> u = string(x->value, "occupancy unknown");
    if (u && *u == "occupied") {
      g.unknown_is_occupied = true;
    } else if (u && *u == "free") {
      g.unknown_is_occupied = false;
    } else {
      if (u) error(x->value, "occupancy unknown must be 'occupied' or 'free', got '" + *u + "'");
      ok = false;
    }
  }
  if (!ok) return;
  namespace fsys = std::filesystem;
  fsys::path full(*path);
  if (full.is_relative()) {
    fsys::path base = opts_.base_dir.empty() ? fsys::path(file_->path()).parent_path()
                                             : fsys::path(opts_.base_dir);
    full = base / full;
  }
  std::string ext = full.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext != ".pgm") {
    error(img->value, "occupancy image '" + *path +
                          "' is not a PGM file; vrpc reads PGM (P2/P5) "
                          "only: convert it, e.g. 'convert " +
                          *path + " map.pgm'");
    return;
  }
  std::ifstream in(full, std::ios::binary);
  if (!in) {
    error(img->value, "cannot open occupancy image '" + *path +
                          "' (a relative path is relative to the map file)");
    return;
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  GrayImage im;
  try {
    im = parse_pgm(bytes.str());
  } catch (const std::runtime_error& e) {
    error(img->value, "occupancy image '" + *path + "': " + e.what());
    return;
  }
  g.image = *path;
  g.width = im.width;
  g.height = im.height;
  g.resolution = *r;
  g.origin = {(*o)[0], (*o)[1]};
  g.cells.resize(static_cast<std::size_t>(g.width) * g.height);
  for (int row = 0; row < g.height; ++row)
    for (int col = 0; col < g.width; ++col) {
      double v = static_cast<double>(im.at(col, g.height - 1 - row)) / im.max_value;
      double p = negate ? v : 1 - v;  // ROS map_server: dark pixels are occupied
      std::uint8_t c = p > occ ? OccupancyGrid::kOccupied
                               : (p < fr ? OccupancyGrid::kFree : OccupancyGrid::kUnknown);
      g.cells[static_cast<std::size_t>(row) * g.width + col] = c;
    }
  map_.occupancy = std::move(g);
}

void Loader::regions(const Field& f) {
  if (!sequence(f.value, "regions")) return;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    const YAML::Node& rn = f.value[i];
    std::optional<Fields> fs =
        fields(rn, "region " + std::to_string(i + 1), {"name", "polygon", "level"});
    if (!fs) continue;
    const Field* n = require(*fs, "name", "region " + std::to_string(i + 1));
    if (!n) continue;
    std::optional<std::string> name = prop_name(n->value, "region name");
    if (!name) continue;
    std::string what = "region '" + *name + "'";
    const Field* p = require(*fs, "polygon", what);
    if (!p) continue;
    Region r;
    r.name = *name;
    r.span = span(n->value);
    if (const Field* l = fs->get("level")) {
      std::optional<long> lv = integer(l->value, what + " level");
      if (!lv) continue;
      r.level = static_cast<int>(*lv);
    }
    std::optional<Polygon> poly = polygon(p->value, what);
    if (!poly) continue;
    r.polygon = *poly;
    if (const Region* prev = map_.find_region(r.name)) {
      Diagnostic& d = error(n->value, "duplicate region '" + r.name + "'");
      note(d, prev->span, "first defined here");
      continue;
    }
    map_.regions.push_back(std::move(r));
  }
}

void Loader::objects(const Field& f) {
  if (!sequence(f.value, "objects")) return;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    const YAML::Node& on = f.value[i];
    std::string what = "object " + std::to_string(i + 1);
    std::optional<Fields> fs = fields(on, what, {"class", "id", "position", "radius", "movable"});
    if (!fs) continue;
    const Field* c = require(*fs, "class", what);
    const Field* id = require(*fs, "id", what);
    const Field* pos = require(*fs, "position", what);
    if (!c || !id || !pos) continue;
    ObjectInstance o;
    std::optional<std::string> cls = prop_name(c->value, "object class");
    std::optional<std::string> ids = string(id->value, "object id");
    if (!cls || !ids) continue;
    what = "object '" + *ids + "'";
    std::optional<Point> p = point(pos->value, what + " position");
    if (!p) continue;
    o.object_class = *cls;
    o.id = *ids;
    o.position = *p;
    o.span = span(id->value);
    if (const Field* r = fs->get("radius")) {
      std::optional<double> v = positive(r->value, what + " radius");
      if (!v) continue;
      o.radius = *v;
    }
    if (const Field* m = fs->get("movable")) {
      std::optional<bool> v = boolean(m->value, what + " movable");
      if (!v) continue;
      o.movable = *v;
    }
    if (const ObjectInstance* prev = map_.find_object(o.id)) {
      Diagnostic& d = error(id->value, "duplicate object id '" + o.id + "'");
      note(d, prev->span, "first defined here");
      continue;
    }
    if (const Region* r = map_.find_region(o.object_class)) {
      Diagnostic& d = error(c->value, "object class '" + o.object_class +
                                          "' is also a region name; a proposition must name one "
                                          "or the other");
      note(d, r->span, "region defined here");
      continue;
    }
    map_.objects.push_back(std::move(o));
  }
}

void Loader::classes(const Field& f) {
  if (!sequence(f.value, "classes")) return;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    std::optional<std::string> c = prop_name(f.value[i], "object class");
    if (!c) continue;
    if (std::find(map_.declared_classes.begin(), map_.declared_classes.end(), *c) !=
        map_.declared_classes.end()) {
      error(f.value[i], "class '" + *c + "' is listed twice");
      continue;
    }
    if (map_.find_region(*c)) {
      error(f.value[i], "class '" + *c + "' is also a region name");
      continue;
    }
    map_.declared_classes.push_back(*c);
  }
}

void Loader::terrain(const Field& f) {
  if (!sequence(f.value, "terrain")) return;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    const YAML::Node& tn = f.value[i];
    std::string what = "terrain " + std::to_string(i + 1);
    std::optional<Fields> fs =
        fields(tn, what, {"kind", "name", "polygon", "levels", "rise", "step_height", "up_yaw"});
    if (!fs) continue;
    const Field* k = require(*fs, "kind", what);
    const Field* n = require(*fs, "name", what);
    const Field* p = require(*fs, "polygon", what);
    if (!k || !n || !p) continue;
    TerrainArea t;
    std::optional<std::string> name = string(n->value, "terrain name");
    std::optional<std::string> kind = string(k->value, "terrain kind");
    if (!name || !kind) continue;
    what = "terrain '" + *name + "'";
    t.name = *name;
    t.span = span(n->value);
    if (*kind == "stairs") {
      t.kind = TerrainKind::kStairs;
    } else if (*kind == "rough") {
      t.kind = TerrainKind::kRough;
    } else {
      std::string close = closest_match(*kind, {"stairs", "rough"});
      error(k->value,
            "unknown terrain kind '" + *kind + "'" +
                (close.empty() ? "; kinds are stairs, rough" : "; did you mean '" + close + "'?"));
      continue;
    }
    std::optional<Polygon> poly = polygon(p->value, what);
    if (!poly) continue;
    t.polygon = *poly;
    if (t.kind == TerrainKind::kStairs) {
      const Field* lv = require(*fs, "levels", what);
      const Field* rise = require(*fs, "rise", what);
      if (!lv || !rise) continue;
      if (!lv->value.IsSequence() || lv->value.size() != 2) {
        error(lv->value, what + " levels must be [bottom, top]");
        continue;
      }
      std::optional<long> l0 = integer(lv->value[0], what + " level"),
                          l1 = integer(lv->value[1], what + " level");
      std::optional<double> r = positive(rise->value, what + " rise");
      if (!l0 || !l1 || !r) continue;
      if (*l0 == *l1) {
        error(lv->value, what + " connects level " + std::to_string(*l0) + " to itself");
        continue;
      }
      t.from_level = static_cast<int>(*l0);
      t.to_level = static_cast<int>(*l1);
      t.rise = *r;
      t.step_height = std::min(0.17, t.rise);
      if (const Field* s = fs->get("step_height")) {
        std::optional<double> v = positive(s->value, what + " step_height");
        if (!v) continue;
        if (*v > t.rise) {
          error(s->value, what + " step_height " + format_number(*v) + " exceeds its rise " +
                              format_number(t.rise));
          continue;
        }
        t.step_height = *v;
      }
      if (const Field* y = fs->get("up_yaw")) {
        std::optional<double> v = number(y->value, what + " up_yaw");
        if (!v) continue;
        t.up_yaw = *v;
      }
    } else {
      for (const char* key : {"levels", "rise", "step_height", "up_yaw"})
        if (const Field* x = fs->get(key))
          error(x->key_node, what + ": '" + key + "' applies to stairs only");
    }
    bool dup = false;
    for (const TerrainArea& prev : map_.terrain)
      if (prev.name == t.name) {
        Diagnostic& d = error(n->value, "duplicate terrain '" + t.name + "'");
        note(d, prev.span, "first defined here");
        dup = true;
      }
    if (!dup) map_.terrain.push_back(std::move(t));
  }
}

void Loader::robot(const Field& f) {
  std::optional<Fields> fs = fields(f.value, "robot", {"footprint_radius"});
  if (!fs) return;
  if (const Field* r = fs->get("footprint_radius"))
    if (std::optional<double> v = positive(r->value, "robot footprint_radius"))
      map_.robot.footprint_radius = *v;
}

void Loader::start(const Field& f) {
  std::optional<Fields> fs = fields(f.value, "start", {"x", "y", "yaw", "name"});
  if (!fs) return;
  const Field* x = require(*fs, "x", "start");
  const Field* y = require(*fs, "y", "start");
  if (!x || !y) return;
  std::optional<double> vx = number(x->value, "start x"), vy = number(y->value, "start y");
  if (!vx || !vy) return;
  map_.robot.start = {*vx, *vy, 0};
  if (const Field* yaw = fs->get("yaw"))
    map_.robot.start.yaw = number(yaw->value, "start yaw").value_or(0);
  if (const Field* n = fs->get("name"))
    map_.robot.start_name = string(n->value, "start name").value_or("");
  map_.robot.start_span = span(f.key_node);
}

}  // namespace

MapParse load_map(std::shared_ptr<const SourceFile> file, const MapLoadOptions& options) {
  return Loader(std::move(file), options).run();
}

MapParse load_map_file(const std::string& path, const MapLoadOptions& options) {
  std::shared_ptr<const SourceFile> file;
  try {
    file = SourceFile::read(path);
  } catch (const std::runtime_error& e) {
    MapParse out;
    out.diags.error(nullptr, {}, e.what());
    return out;
  }
  return load_map(file, options);
}

}  // namespace vrpc::world
