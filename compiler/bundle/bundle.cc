#include "compiler/bundle/bundle.h"

#include <nlohmann/json.hpp>

#include "compiler/common/atomic_write.h"

namespace vrpc::bundle {

using nlohmann::ordered_json;

namespace {

ordered_json xy(const XY& p) { return ordered_json::array({p.x, p.y}); }

ordered_json steps(const std::vector<Step>& s) {
  ordered_json a = ordered_json::array();
  for (const Step& st : s) a.push_back({{"x", st.at.x}, {"y", st.at.y}, {"q", st.q}});
  return a;
}

}  // namespace

std::string to_json(const Bundle& b) {
  ordered_json j;
  j["format"] = b.format;
  j["version"] = b.version;
  j["generator"] = b.generator;
  j["spec"] = {{"path", b.spec.path}, {"sha256", b.spec.sha256}, {"text", b.spec_text}};
  j["map"] = {{"path", b.map.path}, {"sha256", b.map.sha256}};
  j["task"] = b.task;
  ordered_json props = ordered_json::array();
  for (const Proposition& p : b.propositions) {
    ordered_json o = {{"name", p.name}, {"kind", p.kind}};
    if (!p.object_class.empty()) o["class"] = p.object_class;
    if (!p.binding.empty()) o["binding"] = p.binding;
    props.push_back(o);
  }
  j["propositions"] = props;
  j["nba"] = {{"hoa", b.nba_hoa}};
  j["lasso"] = {{"prefix", steps(b.lasso.prefix)}, {"suffix", steps(b.lasso.suffix)},
                {"prefix_cost", b.lasso.prefix_cost}, {"suffix_cost", b.lasso.suffix_cost},
                {"cost", b.lasso.cost}, {"beta", b.lasso.beta}};
  ordered_json gs = ordered_json::array();
  for (const Subgoal& g : b.subgoals) {
    ordered_json o;
    o["index"] = g.index;
    o["phase"] = g.phase;
    o["from"] = g.from;
    o["to"] = g.to;
    ordered_json edges = ordered_json::array();
    for (auto [a, c] : g.edges) edges.push_back({a, c});
    o["edges"] = edges;
    o["guard"] = g.guard;
    ordered_json fired = ordered_json::array();
    for (const FiredEdge& f : g.fired)
      fired.push_back({{"from", f.from}, {"to", f.to}, {"guard", f.guard}, {"letter", f.letter},
                       {"at", xy(f.at)}});
    o["fired"] = fired;
    ordered_json ts = ordered_json::array();
    for (const Target& t : g.targets) {
      ordered_json to = {{"kind", t.kind}, {"name", t.name}};
      if (!t.object_class.empty()) to["class"] = t.object_class;
      to["position"] = xy(t.position);
      ts.push_back(to);
    }
    o["targets"] = ts;
    o["avoid"] = g.avoid;
    o["must_fire_immediately"] = g.must_fire_immediately;
    o["start"] = xy(g.start);
    o["locate"] = xy(g.locate);
    ordered_json path = ordered_json::array();
    for (const XY& p : g.path) path.push_back(xy(p));
    o["path"] = path;
    o["relies_on_exploration"] = g.relies_on_exploration;
    gs.push_back(o);
  }
  j["subgoals"] = gs;
  ordered_json pl;
  pl["name"] = b.planner.name;
  pl["status"] = b.planner.status;
  pl["params"] = b.planner.params;
  pl["stats"] = b.planner.stats;
  pl["history"] = b.planner.history;
  j["planner"] = pl;
  return j.dump(2) + "\n";
}

void write_bundle(const std::string& path, const Bundle& b) {
  write_file_atomically(path, to_json(b));
}

namespace {

/// Schema checking with a field path for messages.
class Reader {
 public:
  Reader(std::shared_ptr<const SourceFile> src, Diagnostics& d) : src_(std::move(src)), d_(d) {}

  bool fail(const std::string& path, const std::string& what) {
    d_.error(src_, Span{}, "bundle field '" + path + "' " + what);
    return false;
  }
  const ordered_json* field(const ordered_json& o, const std::string& path, const char* key,
                            ordered_json::value_t type, bool required = true) {
    std::string p = path.empty() ? key : path + "." + key;
    if (!o.is_object()) return fail(path, "must be an object"), nullptr;
    auto it = o.find(key);
    if (it == o.end()) {
      if (required) fail(p, "is missing");
      return nullptr;
    }
    bool ok = it->type() == type ||
              (type == ordered_json::value_t::number_float && it->is_number()) ||
              (type == ordered_json::value_t::number_integer && it->is_number_integer());
    if (!ok) return fail(p, std::string("must be ") + type_name(type)), nullptr;
    return &*it;
  }
  std::string str(const ordered_json& o, const std::string& path, const char* key,
                  bool required = true) {
    auto* f = field(o, path, key, ordered_json::value_t::string, required);
    return f ? f->get<std::string>() : std::string();
  }
  double num(const ordered_json& o, const std::string& path, const char* key) {
    auto* f = field(o, path, key, ordered_json::value_t::number_float);
    return f ? f->get<double>() : 0;
  }
  int integer(const ordered_json& o, const std::string& path, const char* key) {
    auto* f = field(o, path, key, ordered_json::value_t::number_integer);
    return f ? f->get<int>() : 0;
  }
  bool boolean(const ordered_json& o, const std::string& path, const char* key) {
    auto* f = field(o, path, key, ordered_json::value_t::boolean);
    return f ? f->get<bool>() : false;
  }
  const ordered_json* array(const ordered_json& o, const std::string& path, const char* key) {
    return field(o, path, key, ordered_json::value_t::array);
  }
  const ordered_json* object(const ordered_json& o, const std::string& path, const char* key) {
    return field(o, path, key, ordered_json::value_t::object);
  }
  XY xy(const ordered_json& v, const std::string& path) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      return fail(path, "must be [x, y]"), XY{};
    return {v[0].get<double>(), v[1].get<double>()};
  }
  std::vector<Step> steps(const ordered_json& o, const std::string& path, const char* key) {
    std::vector<Step> out;
    if (auto* a = array(o, path, key))
      for (std::size_t i = 0; i < a->size(); ++i) {
        std::string p = path + "." + key + "[" + std::to_string(i) + "]";
        out.push_back({{num((*a)[i], p, "x"), num((*a)[i], p, "y")}, integer((*a)[i], p, "q")});
      }
    return out;
  }

 private:
  static const char* type_name(ordered_json::value_t t) {
    switch (t) {
      case ordered_json::value_t::string: return "a string";
      case ordered_json::value_t::number_float: return "a number";
      case ordered_json::value_t::number_integer: return "an integer";
      case ordered_json::value_t::boolean: return "true or false";
      case ordered_json::value_t::array: return "an array";
      case ordered_json::value_t::object: return "an object";
      default: return "of another type";
    }
  }
  std::shared_ptr<const SourceFile> src_;
  Diagnostics& d_;
};

}  // namespace

BundleRead parse_bundle(std::shared_ptr<const SourceFile> src) {
  BundleRead r;
  ordered_json j;
  try {
    j = ordered_json::parse(src->text());
  } catch (const nlohmann::json::parse_error& e) {
    std::uint32_t at = static_cast<std::uint32_t>(e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    std::size_t cut = what.find("syntax error");
    r.diags.error(src, Span{at, at + 1},
                  "not valid JSON: " + (cut == std::string::npos ? what : what.substr(cut)));
    return r;
  }
  Reader rd(src, r.diags);
  Bundle b;
  b.format = rd.str(j, "", "format");
  if (r.diags.has_errors()) return r;
  if (b.format != kFormatName) {
    rd.fail("format", "is '" + b.format + "', expected '" + kFormatName + "'");
    return r;
  }
  b.version = rd.integer(j, "", "version");
  if (!r.diags.has_errors() && b.version != kFormatVersion) {
    rd.fail("version", "is " + std::to_string(b.version) + "; this vrpc reads version " +
                           std::to_string(kFormatVersion));
    return r;
  }
  b.generator = rd.str(j, "", "generator");
  if (auto* s = rd.object(j, "", "spec")) {
    b.spec = {rd.str(*s, "spec", "path"), rd.str(*s, "spec", "sha256")};
    b.spec_text = rd.str(*s, "spec", "text");
  }
  if (auto* m = rd.object(j, "", "map")) b.map = {rd.str(*m, "map", "path"), rd.str(*m, "map", "sha256")};
  b.task = rd.str(j, "", "task");
  if (auto* ps = rd.array(j, "", "propositions"))
    for (std::size_t i = 0; i < ps->size(); ++i) {
      std::string p = "propositions[" + std::to_string(i) + "]";
      const ordered_json& o = (*ps)[i];
      b.propositions.push_back({rd.str(o, p, "name"), rd.str(o, p, "kind"),
                                rd.str(o, p, "class", false), rd.str(o, p, "binding", false)});
    }
  if (auto* n = rd.object(j, "", "nba")) b.nba_hoa = rd.str(*n, "nba", "hoa");
  if (auto* l = rd.object(j, "", "lasso")) {
    b.lasso.prefix = rd.steps(*l, "lasso", "prefix");
    b.lasso.suffix = rd.steps(*l, "lasso", "suffix");
    b.lasso.prefix_cost = rd.num(*l, "lasso", "prefix_cost");
    b.lasso.suffix_cost = rd.num(*l, "lasso", "suffix_cost");
    b.lasso.cost = rd.num(*l, "lasso", "cost");
    b.lasso.beta = rd.num(*l, "lasso", "beta");
  }
  if (auto* gs = rd.array(j, "", "subgoals"))
    for (std::size_t i = 0; i < gs->size(); ++i) {
      std::string p = "subgoals[" + std::to_string(i) + "]";
      const ordered_json& o = (*gs)[i];
      Subgoal g;
      g.index = rd.integer(o, p, "index");
      g.phase = rd.str(o, p, "phase");
      g.from = rd.integer(o, p, "from");
      g.to = rd.integer(o, p, "to");
      if (auto* es = rd.array(o, p, "edges")) {
        for (const auto& e : *es) {
          if (e.is_array() && e.size() == 2 && e[0].is_number_integer() && e[1].is_number_integer())
            g.edges.emplace_back(e[0].get<int>(), e[1].get<int>());
          else
            rd.fail(p + ".edges", "must hold [from, to] pairs of integers");
        }
      }
      g.guard = rd.str(o, p, "guard");
      if (o.contains("fired"))  // optional: bundles written before it existed lack it
        if (auto* fs = rd.array(o, p, "fired"))
          for (std::size_t k = 0; k < fs->size(); ++k) {
            std::string fp = p + ".fired[" + std::to_string(k) + "]";
            const ordered_json& f = (*fs)[k];
            FiredEdge fe;
            fe.from = rd.integer(f, fp, "from");
            fe.to = rd.integer(f, fp, "to");
            fe.guard = rd.str(f, fp, "guard");
            fe.letter = rd.integer(f, fp, "letter");
            if (f.contains("at"))
              fe.at = rd.xy(f["at"], fp + ".at");
            else
              rd.fail(fp + ".at", "is missing");
            g.fired.push_back(fe);
          }
      if (auto* ts = rd.array(o, p, "targets"))
        for (std::size_t k = 0; k < ts->size(); ++k) {
          std::string tp = p + ".targets[" + std::to_string(k) + "]";
          const ordered_json& t = (*ts)[k];
          Target tg{
              rd.str(t, tp, "kind"), rd.str(t, tp, "name"), rd.str(t, tp, "class", false), {}};
          if (t.contains("position")) tg.position = rd.xy(t["position"], tp + ".position");
          g.targets.push_back(tg);
        }
      if (auto* av = rd.array(o, p, "avoid")) {
        for (const auto& a : *av) {
          if (a.is_string())
            g.avoid.push_back(a.get<std::string>());
          else
            rd.fail(p + ".avoid", "must hold strings");
        }
      }
      g.must_fire_immediately = rd.boolean(o, p, "must_fire_immediately");
      if (o.contains("start"))
        g.start = rd.xy(o["start"], p + ".start");
      else
        rd.fail(p + ".start", "is missing");
      if (o.contains("locate"))
        g.locate = rd.xy(o["locate"], p + ".locate");
      else
        rd.fail(p + ".locate", "is missing");
      if (auto* path = rd.array(o, p, "path"))
        for (std::size_t k = 0; k < path->size(); ++k)
          g.path.push_back(rd.xy((*path)[k], p + ".path[" + std::to_string(k) + "]"));
      g.relies_on_exploration = rd.boolean(o, p, "relies_on_exploration");
      b.subgoals.push_back(std::move(g));
    }
  if (auto* pl = rd.object(j, "", "planner")) {
    b.planner.name = rd.str(*pl, "planner", "name");
    b.planner.status = rd.str(*pl, "planner", "status");
    // planner.params and planner.stats: objects of numbers.
    auto numbers = [&](const std::string& field, std::map<std::string, double>& into) {
      if (auto* o = rd.object(*pl, "planner", field.c_str())) {
        for (auto it = o->begin(); it != o->end(); ++it) {
          if (it->is_number())
            into[it.key()] = it->get<double>();
          else
            rd.fail("planner." + field + "." + it.key(), "must be a number");
        }
      }
    };
    numbers("params", b.planner.params);
    numbers("stats", b.planner.stats);
    if (auto* h = rd.array(*pl, "planner", "history")) {
      for (const auto& row : *h) {
        if (row.is_array() && row.size() == 3)
          b.planner.history.push_back(row.get<std::vector<double>>());
        else
          rd.fail("planner.history", "must hold [iteration, seconds, cost] rows");
      }
    }
  }
  if (!r.diags.has_errors()) r.bundle = std::move(b);
  return r;
}

}  // namespace vrpc::bundle
