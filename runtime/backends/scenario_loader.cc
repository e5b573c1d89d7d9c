#include "runtime/backends/scenario_loader.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "compiler/world/map_loader.h"
#include "compiler/world/world.h"
#include "compiler/world/yaml_reader.h"

namespace vrpc::backends {
namespace {

using world::Field;
using world::Fields;
using world::format_number;
using world::join_names;

/// The scenario-specific reading on top of the typed YAML readers.
class Loader : private world::YamlReader {
 public:
  Loader(std::shared_ptr<const SourceFile> file, const ScenarioLoadOptions& opts)
      : YamlReader(std::move(file)), opts_(opts) {}

  ScenarioParse run();

 private:
  ScenarioParse run_unguarded();
  bool header(const Fields& top);
  bool map(const Field& f);
  void robot(const Field& f);
  void heights(const Field& f);
  void camera(const Field& f);
  void detector(const Field& f);
  void map_instances(const Field& f);
  void extra_objects(const Field& f);
  void geometry_checks();

  /// The fields of one instance entry shared by `instances` and `objects`.
  void instance_common(const Fields& fs, const std::string& what, SimInstance& si);
  std::optional<Shape> shape(const YAML::Node& n, const std::string& what,
                             const std::string& object_class);
  std::optional<Route> route(const YAML::Node& n, const std::string& what);
  std::optional<double> probability(const YAML::Node& n, const std::string& what);
  std::optional<double> non_negative(const YAML::Node& n, const std::string& what);
  /// Reads a number into `out` when the key is present (leaves it otherwise).
  void number_field(const Fields& fs, const std::string& key, const std::string& what, double& out,
                    bool positive_only);

  ScenarioLoadOptions opts_;
  Scenario sc_;
  std::optional<YAML::Node> start_node_;  ///< the robot start override, when given
};

ScenarioParse Loader::run() {
  try {
    return run_unguarded();
  } catch (const YAML::Exception& e) {
    ScenarioParse out;
    out.diags = std::move(diags_);
    out.diags.error(file_, Span{offset(e.mark), offset(e.mark)},
                    "cannot read the scenario: " + e.msg);
    return out;
  }
}

ScenarioParse Loader::run_unguarded() {
  ScenarioParse out;
  std::optional<YAML::Node> doc =
      load_document("scenario", kScenarioFormatName, "'format', 'version' and 'map'");
  if (!doc) {
    out.diags = std::move(diags_);
    return out;
  }
  YAML::Node root = *doc;
  std::optional<Fields> top =
      fields(root, "the scenario",
             {"format", "version", "name", "map", "seed", "time_limit", "robot", "heights",
              "camera", "detector", "instances", "objects"});
  if (top && header(*top)) {
    if (const Field* f = require(*top, "map", "the scenario"); f && map(*f)) {
      if (const Field* n = top->get("name")) sc_.name = string(n->value, "name").value_or("");
      if (const Field* s = top->get("seed")) {
        std::optional<long> v = integer(s->value, "seed");
        if (v && *v < 0)
          error(s->value, "seed must be a non-negative integer, got " + s->value.Scalar());
        else if (v)
          sc_.seed = static_cast<std::uint64_t>(*v);
      }
      number_field(*top, "time_limit", "time_limit", sc_.time_limit, true);
      if (const Field* f = top->get("robot")) robot(*f);
      if (const Field* f = top->get("heights")) heights(*f);
      if (const Field* f = top->get("camera")) camera(*f);
      if (const Field* f = top->get("detector")) detector(*f);
      if (const Field* f = top->get("instances")) map_instances(*f);
      if (const Field* f = top->get("objects")) extra_objects(*f);
      if (!diags_.has_errors()) geometry_checks();
    }
  }
  if (!diags_.has_errors()) out.scenario = std::move(sc_);
  out.diags = std::move(diags_);
  return out;
}

bool Loader::header(const Fields& top) {
  std::size_t before = diags_.error_count();
  if (const Field* f = require(top, "format", "the scenario")) {
    string(f->value, "format");  // a scalar other than kScenarioFormatName: load_document
  }
  if (const Field* v = require(top, "version", "the scenario")) {
    std::optional<long> n = integer(v->value, "version");
    if (n && *n != kScenarioFormatVersion)
      error(v->value, "scenario format version " + std::to_string(*n) +
                          " is not supported; this vrpc reads version " +
                          std::to_string(kScenarioFormatVersion));
  }
  return diags_.error_count() == before;
}

bool Loader::map(const Field& f) {
  std::optional<std::string> rel = string(f.value, "map");
  if (!rel) return false;
  namespace fs = std::filesystem;
  std::string base = opts_.base_dir;
  if (base.empty()) base = fs::path(file_->path()).parent_path().string();
  fs::path p =
      fs::path(*rel).is_absolute() || base.empty() ? fs::path(*rel) : fs::path(base) / *rel;
  std::string path = p.lexically_normal().string();
  if (!fs::exists(path)) {
    error(f.value, "map file '" + path +
                       "' does not exist (the path is relative to the "
                       "scenario file's directory)");
    return false;
  }
  world::MapLoadOptions mo;
  mo.connectivity_checks = false;
  world::MapParse mp = world::load_map_file(path, mo);
  diags_.append(mp.diags);
  if (!mp.map) {
    error(f.value, "the map '" + *rel + "' has errors (reported above)");
    return false;
  }
  sc_ = scenario_from_map(std::move(*mp.map));
  sc_.map_path = path;
  return true;
}

void Loader::number_field(const Fields& fs, const std::string& key, const std::string& what,
                          double& out, bool positive_only) {
  const Field* f = fs.get(key);
  if (!f) return;
  std::optional<double> v = positive_only ? positive(f->value, what) : non_negative(f->value, what);
  if (v) out = *v;
}

std::optional<double> Loader::non_negative(const YAML::Node& n, const std::string& what) {
  std::optional<double> v = number(n, what);
  if (v && *v < 0) {
    error(n, what + " must be zero or positive, got " + n.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<double> Loader::probability(const YAML::Node& n, const std::string& what) {
  std::optional<double> v = number(n, what);
  if (v && (*v < 0 || *v > 1)) {
    error(n, what + " must be a probability in [0, 1], got " + n.Scalar());
    return std::nullopt;
  }
  return v;
}

void Loader::robot(const Field& f) {
  std::optional<Fields> fs = fields(f.value, "robot",
                                    {"start", "max_speed", "max_reverse_speed", "max_lateral_speed",
                                     "max_yaw_rate", "max_accel", "max_yaw_accel"});
  if (!fs) return;
  RobotLimits& l = sc_.limits;
  number_field(*fs, "max_speed", "robot max_speed", l.max_speed, true);
  number_field(*fs, "max_reverse_speed", "robot max_reverse_speed", l.max_reverse_speed, false);
  number_field(*fs, "max_lateral_speed", "robot max_lateral_speed", l.max_lateral_speed, false);
  number_field(*fs, "max_yaw_rate", "robot max_yaw_rate", l.max_yaw_rate, true);
  number_field(*fs, "max_accel", "robot max_accel", l.max_accel, true);
  number_field(*fs, "max_yaw_accel", "robot max_yaw_accel", l.max_yaw_accel, true);
  if (const Field* s = fs->get("start")) {
    std::optional<Fields> ss = fields(s->value, "robot start", {"x", "y", "yaw"});
    if (!ss) return;
    const Field* x = require(*ss, "x", "robot start");
    const Field* y = require(*ss, "y", "robot start");
    if (!x || !y) return;
    std::optional<double> vx = number(x->value, "robot start x");
    std::optional<double> vy = number(y->value, "robot start y");
    std::optional<double> yaw = 0.0;
    if (const Field* w = ss->get("yaw")) yaw = number(w->value, "robot start yaw");
    if (!vx || !vy || !yaw) return;
    world::Point p{*vx, *vy};
    if (!sc_.map.bounds.contains(p)) {
      error(s->value, "robot start (" + format_number(p.x) + ", " + format_number(p.y) +
                          ") is outside the map's bounds");
      return;
    }
    sc_.start = {p.x, p.y, *yaw};
    start_node_ = s->value;
  }
}

void Loader::heights(const Field& f) {
  std::optional<Fields> fs = fields(f.value, "heights", {"walls", "obstacles", "grid", "named"});
  if (!fs) return;
  number_field(*fs, "walls", "heights walls", sc_.heights.walls, true);
  number_field(*fs, "obstacles", "heights obstacles", sc_.heights.obstacles, true);
  number_field(*fs, "grid", "heights grid", sc_.heights.grid, true);
  const Field* named = fs->get("named");
  if (!named) return;
  std::vector<std::string> names;
  for (const world::Obstacle& o : sc_.map.obstacles)
    if (!o.name.empty()) names.push_back(o.name);
  std::optional<Fields> ns = fields(named->value, "heights named", names);
  if (!ns) return;
  for (const Field& e : ns->entries)
    if (auto h = positive(e.value, "height of obstacle '" + e.key + "'"))
      sc_.heights.named.emplace_back(e.key, *h);
}

void Loader::camera(const Field& f) {
  std::optional<Fields> fs = fields(f.value, "camera",
                                    {"forward", "height", "pitch_deg", "hfov_deg", "image", "rate",
                                     "min_range", "max_range", "depth_noise", "rgb"});
  if (!fs) return;
  CameraModel& c = sc_.camera;
  if (const Field* g = fs->get("forward"))
    c.forward = number(g->value, "camera forward").value_or(c.forward);
  number_field(*fs, "height", "camera height", c.height, true);
  if (const Field* g = fs->get("pitch_deg")) {
    std::optional<double> v = number(g->value, "camera pitch_deg");
    if (v && std::abs(*v) >= 89)
      error(g->value, "camera pitch_deg must be within (-89, 89), got " + g->value.Scalar());
    else if (v)
      c.pitch_deg = *v;
  }
  if (const Field* g = fs->get("hfov_deg")) {
    std::optional<double> v = positive(g->value, "camera hfov_deg");
    if (v && *v >= 170)
      error(g->value, "camera hfov_deg must be below 170, got " + g->value.Scalar());
    else if (v)
      c.hfov_deg = *v;
  }
  if (const Field* g = fs->get("image")) {
    if (auto v = numbers(g->value, "camera image", 2, "[width, height] in pixels")) {
      if ((*v)[0] < 8 || (*v)[1] < 8 || (*v)[0] > 4096 || (*v)[1] > 4096 ||
          (*v)[0] != std::floor((*v)[0]) || (*v)[1] != std::floor((*v)[1]))
        error(g->value, "camera image must be whole numbers of pixels in [8, 4096]");
      else {
        c.width = static_cast<int>((*v)[0]);
        c.height_px = static_cast<int>((*v)[1]);
      }
    }
  }
  number_field(*fs, "rate", "camera rate", c.rate, true);
  number_field(*fs, "min_range", "camera min_range", c.min_range, false);
  number_field(*fs, "max_range", "camera max_range", c.max_range, true);
  number_field(*fs, "depth_noise", "camera depth_noise", c.depth_noise, false);
  if (const Field* g = fs->get("rgb")) c.rgb = boolean(g->value, "camera rgb").value_or(c.rgb);
  if (c.min_range >= c.max_range)
    error(f.value, "camera min_range " + format_number(c.min_range) + " must be below max_range " +
                       format_number(c.max_range));
}

void Loader::detector(const Field& f) {
  std::optional<Fields> fs = fields(
      f.value, "detector",
      {"miss_rate", "false_positive_rate", "box_jitter", "min_visible_fraction", "min_box_pixels"});
  if (!fs) return;
  DetectorModel& d = sc_.detector;
  if (const Field* g = fs->get("miss_rate"))
    d.miss_rate = probability(g->value, "detector miss_rate").value_or(d.miss_rate);
  if (const Field* g = fs->get("false_positive_rate"))
    d.false_positive_rate =
        probability(g->value, "detector false_positive_rate").value_or(d.false_positive_rate);
  number_field(*fs, "box_jitter", "detector box_jitter", d.box_jitter, false);
  if (const Field* g = fs->get("min_visible_fraction"))
    d.min_visible_fraction =
        probability(g->value, "detector min_visible_fraction").value_or(d.min_visible_fraction);
  if (const Field* g = fs->get("min_box_pixels")) {
    std::optional<long> v = integer(g->value, "detector min_box_pixels");
    if (v && *v < 1)
      error(g->value, "detector min_box_pixels must be at least 1, got " + g->value.Scalar());
    else if (v)
      d.min_box_pixels = static_cast<int>(*v);
  }
}

std::optional<Shape> Loader::shape(const YAML::Node& n, const std::string& what,
                                   const std::string& object_class) {
  std::optional<Fields> fs =
      fields(n, what + " shape", {"kind", "radius", "height", "size", "yaw"});
  if (!fs) return std::nullopt;
  const Field* k = require(*fs, "kind", what + " shape");
  if (!k) return std::nullopt;
  std::optional<std::string> kind = string(k->value, what + " shape kind");
  if (!kind) return std::nullopt;
  Shape def = default_shape(object_class);
  if (*kind == "cylinder") {
    for (const char* bad : {"size", "yaw"})
      if (const Field* b = fs->get(bad)) {
        error(b->key_node,
              what + ": a cylinder has 'radius' and 'height', not '" + std::string(bad) + "'");
        return std::nullopt;
      }
    double r = def.kind == Shape::kCylinder ? def.radius : 0.2, h = def.height;
    if (const Field* g = fs->get("radius")) {
      auto v = positive(g->value, what + " shape radius");
      if (!v) return std::nullopt;
      r = *v;
    }
    if (const Field* g = fs->get("height")) {
      auto v = positive(g->value, what + " shape height");
      if (!v) return std::nullopt;
      h = *v;
    }
    return Shape::cylinder(r, h);
  }
  if (*kind == "box") {
    for (const char* bad : {"radius", "height"})
      if (const Field* b = fs->get(bad)) {
        error(b->key_node,
              what + ": a box has 'size: [sx, sy, sz]' and 'yaw', not '" + std::string(bad) + "'");
        return std::nullopt;
      }
    const Field* s = require(*fs, "size", what + " box shape");
    if (!s) return std::nullopt;
    auto v = numbers(s->value, what + " box size", 3, "[sx, sy, sz] in metres");
    if (!v) return std::nullopt;
    if ((*v)[0] <= 0 || (*v)[1] <= 0 || (*v)[2] <= 0) {
      error(s->value, what + " box size must be three positive numbers");
      return std::nullopt;
    }
    double yaw = 0;
    if (const Field* y = fs->get("yaw")) {
      auto w = number(y->value, what + " box yaw");
      if (!w) return std::nullopt;
      yaw = *w;
    }
    return Shape::box((*v)[0], (*v)[1], (*v)[2], yaw);
  }
  error(k->value, what + ": unknown shape kind '" + *kind + "'; shapes are cylinder, box");
  return std::nullopt;
}

std::optional<Route> Loader::route(const YAML::Node& n, const std::string& what) {
  std::optional<Fields> fs = fields(n, what + " route", {"waypoints", "speed", "mode", "start"});
  if (!fs) return std::nullopt;
  Route r;
  const Field* w = require(*fs, "waypoints", what + " route");
  if (!w) return std::nullopt;
  if (!w->value.IsSequence() || w->value.size() == 0) {
    error(w->value,
          what + " route waypoints must be a non-empty list of [x, y] or {at: [x, y], pause: s}");
    return std::nullopt;
  }
  for (std::size_t i = 0; i < w->value.size(); ++i) {
    const YAML::Node& p = w->value[i];
    std::string pw = what + " waypoint " + std::to_string(i + 1);
    Waypoint wp;
    if (p.IsMap()) {
      std::optional<Fields> ps = fields(p, pw, {"at", "pause"});
      if (!ps) return std::nullopt;
      const Field* at = require(*ps, "at", pw);
      if (!at) return std::nullopt;
      auto pt = point(at->value, pw);
      if (!pt) return std::nullopt;
      wp.position = *pt;
      if (const Field* pa = ps->get("pause")) {
        auto v = non_negative(pa->value, pw + " pause");
        if (!v) return std::nullopt;
        wp.pause = *v;
      }
    } else {
      auto pt = point(p, pw);
      if (!pt) return std::nullopt;
      wp.position = *pt;
    }
    if (!sc_.map.bounds.contains(wp.position)) {
      error(p, pw + " (" + format_number(wp.position.x) + ", " + format_number(wp.position.y) +
                   ") is outside the map's bounds");
      return std::nullopt;
    }
    r.waypoints.push_back(wp);
  }
  if (const Field* s = fs->get("speed")) {
    auto v = positive(s->value, what + " route speed");
    if (!v) return std::nullopt;
    r.speed = *v;
  }
  if (const Field* m = fs->get("mode")) {
    auto v = string(m->value, what + " route mode");
    if (!v) return std::nullopt;
    if (*v == "loop")
      r.loop = true;
    else if (*v == "once")
      r.loop = false;
    else {
      error(m->value, what + " route mode '" + *v + "' is not a mode; modes are loop, once");
      return std::nullopt;
    }
  }
  if (const Field* s = fs->get("start")) {
    auto v = non_negative(s->value, what + " route start");
    if (!v) return std::nullopt;
    r.start_time = *v;
  }
  return r;
}

void Loader::instance_common(const Fields& fs, const std::string& what, SimInstance& si) {
  if (const Field* f = fs.get("shape"))
    if (auto s = shape(f->value, what, si.object_class)) si.shape = *s;
  if (const Field* f = fs.get("colour")) {
    if (auto v = numbers(f->value, what + " colour", 3, "[r, g, b] with values 0..255")) {
      bool ok = true;
      for (double c : *v) ok = ok && c >= 0 && c <= 255;
      if (!ok)
        error(f->value, what + " colour values must be in 0..255");
      else
        for (int i = 0; i < 3; ++i) si.colour[i] = static_cast<std::uint8_t>(std::lround((*v)[i]));
    }
  }
  if (const Field* f = fs.get("solid"))
    si.solid = boolean(f->value, what + " solid").value_or(si.solid);
  if (const Field* f = fs.get("route")) si.route = route(f->value, what);
  if (const Field* f = fs.get("appear"))
    si.appear_time = non_negative(f->value, what + " appear").value_or(si.appear_time);
  if (const Field* f = fs.get("vanish")) {
    auto v = non_negative(f->value, what + " vanish");
    if (v && *v <= si.appear_time)
      error(f->value, what + " vanishes at " + format_number(*v) + " s, not after it appears (" +
                          format_number(si.appear_time) + " s)");
    else if (v)
      si.vanish_time = *v;
  }
}

void Loader::map_instances(const Field& f) {
  if (!sequence(f.value, "instances")) return;
  std::vector<std::string> ids;
  for (const world::ObjectInstance& o : sc_.map.objects) ids.push_back(o.id);
  std::vector<std::pair<std::string, YAML::Node>> seen;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    const YAML::Node& e = f.value[i];
    std::string what = "instance " + std::to_string(i + 1);
    std::optional<Fields> fs = fields(
        e, what,
        {"id", "position", "absent", "shape", "colour", "solid", "route", "appear", "vanish"});
    if (!fs) continue;
    const Field* idf = require(*fs, "id", what);
    if (!idf) continue;
    std::optional<std::string> id = string(idf->value, what + " id");
    if (!id) continue;
    SimInstance* si = nullptr;
    for (SimInstance& s : sc_.instances)
      if (s.from_map && s.id == *id) si = &s;
    if (!si) {
      std::string close = closest_match(*id, ids);
      std::string msg = "the map '" + sc_.map.name + "' has no instance '" + *id + "'";
      msg += close.empty() ? "" : " (did you mean '" + close + "'?)";
      msg += ids.empty()
                 ? "; it has no instances (put new ones under 'objects')"
                 : "; its instances are " + join_names(ids) + " (put new ones under 'objects')";
      error(idf->value, msg);
      continue;
    }
    bool dup = false;
    for (auto& [sid, node] : seen)
      if (sid == *id) {
        Diagnostic& d = error(idf->value, "instance '" + *id + "' is listed twice");
        note(d, span(node), "first listed here");
        dup = true;
      }
    if (dup) continue;
    seen.emplace_back(*id, idf->value);
    what = "instance '" + *id + "'";
    si->span = span(idf->value);
    if (const Field* a = fs->get("absent")) {
      si->absent = boolean(a->value, what + " absent").value_or(false);
      if (si->absent) {
        for (const char* k : {"position", "route", "appear", "vanish"})
          if (const Field* b = fs->get(k))
            error(b->key_node, what + " is absent; '" + std::string(k) + "' means nothing for it");
        continue;
      }
    }
    if (const Field* p = fs->get("position")) {
      if (auto pt = point(p->value, what + " position")) {
        if (!sc_.map.bounds.contains(*pt)) {
          error(p->value, what + " position (" + format_number(pt->x) + ", " +
                              format_number(pt->y) + ") is outside the map's bounds");
        } else {
          const world::ObjectInstance* o = sc_.map.find_object(*id);
          si->moved = !(o && o->position == *pt);
          si->position = *pt;
        }
      }
    }
    instance_common(*fs, what, *si);
  }
}

void Loader::extra_objects(const Field& f) {
  if (!sequence(f.value, "objects")) return;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    const YAML::Node& e = f.value[i];
    std::string what = "object " + std::to_string(i + 1);
    std::optional<Fields> fs = fields(
        e, what,
        {"id", "class", "position", "shape", "colour", "solid", "route", "appear", "vanish"});
    if (!fs) continue;
    const Field* idf = require(*fs, "id", what);
    const Field* cf = require(*fs, "class", what);
    const Field* pf = require(*fs, "position", what);
    if (!idf || !cf || !pf) continue;
    std::optional<std::string> id = string(idf->value, what + " id");
    std::optional<std::string> cls = string(cf->value, what + " class");
    std::optional<world::Point> pt = point(pf->value, what + " position");
    if (!id || !cls || !pt) continue;
    if (const SimInstance* prev = sc_.find(*id)) {
      Diagnostic& d =
          error(idf->value, "id '" + *id + "' is already used by " +
                                (prev->from_map ? "an instance of the map" : "another object") +
                                "; ids must be unique (move a map instance under "
                                "'instances' instead)");
      if (!prev->from_map) note(d, prev->span, "first used here");
      continue;
    }
    if (!sc_.map.bounds.contains(*pt)) {
      error(pf->value, what + " position (" + format_number(pt->x) + ", " + format_number(pt->y) +
                           ") is outside the map's bounds");
      continue;
    }
    SimInstance si;
    si.id = *id;
    si.object_class = *cls;
    si.position = *pt;
    si.shape = default_shape(*cls);
    si.span = span(idf->value);
    what = "object '" + *id + "'";
    instance_common(*fs, what, si);
    sc_.instances.push_back(std::move(si));
  }
}

void Loader::geometry_checks() {
  world::World w(sc_.map);
  if (start_node_ && !w.is_free(sc_.start.position()))
    error(*start_node_, "robot start (" + format_number(sc_.start.x) + ", " +
                            format_number(sc_.start.y) +
                            ") is in collision: the footprint (radius " +
                            format_number(w.footprint_radius()) + " m) touches a solid");
  for (const SimInstance& si : sc_.instances) {
    if (si.absent || si.span.end == 0) continue;
    if (w.collision().disk_collides(si.position, 0))
      diags_.warning(file_, si.span, "instance-in-solid",
                     "instance '" + si.id + "' at (" + format_number(si.position.x) + ", " +
                         format_number(si.position.y) + ") is inside a wall or obstacle");
    if (!si.route) continue;
    world::Point at = si.position;
    std::vector<world::Point> stops;
    for (const Waypoint& wp : si.route->waypoints) stops.push_back(wp.position);
    if (si.route->loop) stops.push_back(si.position);
    for (world::Point p : stops) {
      if (!(at == p) && w.collision().capsule_collides(at, p, si.shape.bounding_radius())) {
        diags_.warning(file_, si.span, "route-through-solid",
                       "the route of '" + si.id + "' from (" + format_number(at.x) + ", " +
                           format_number(at.y) + ") to (" + format_number(p.x) + ", " +
                           format_number(p.y) + ") passes through a wall or obstacle");
        break;
      }
      at = p;
    }
  }
}

}  // namespace

ScenarioParse load_scenario(std::shared_ptr<const SourceFile> file,
                            const ScenarioLoadOptions& options) {
  return Loader(std::move(file), options).run();
}

ScenarioParse load_scenario_file(const std::string& path, const ScenarioLoadOptions& options) {
  std::shared_ptr<const SourceFile> file;
  try {
    file = SourceFile::read(path);
  } catch (const std::runtime_error& e) {
    ScenarioParse out;
    out.diags.error(nullptr, {}, e.what());
    return out;
  }
  return load_scenario(file, options);
}

Scenario load_scenario_or_throw(const std::string& path) {
  ScenarioParse p = load_scenario_file(path);
  if (!p.scenario) throw ScenarioError(render_to_string(p.diags));
  return std::move(*p.scenario);
}

}  // namespace vrpc::backends
