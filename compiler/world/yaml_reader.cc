#include "compiler/world/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace vrpc::world {

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string join_names(const std::vector<std::string>& xs) {
  std::string out;
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + xs[i];
  return out;
}

std::uint32_t YamlReader::offset(const YAML::Mark& m) const {
  if (m.is_null() || m.line < 0) return 0;
  std::uint32_t line = static_cast<std::uint32_t>(m.line) + 1;
  if (line > file_->line_count()) return static_cast<std::uint32_t>(file_->text().size());
  std::string_view lt = file_->line_text(line);
  std::size_t base = lt.data() - file_->text().data();
  return static_cast<std::uint32_t>(base + std::min<std::size_t>(m.column, lt.size()));
}

Span YamlReader::span(const YAML::Node& n) const {
  std::uint32_t b = offset(n.Mark());
  const std::string& t = file_->text();
  std::uint32_t e = b;
  if (b >= t.size()) return {b, b};
  char c = t[b];
  if (c == '[' || c == '{') {
    int depth = 0;
    char quote = 0;
    for (std::uint32_t i = b; i < t.size(); ++i) {
      char ch = t[i];
      if (quote) {
        if (ch == quote) quote = 0;
      } else if (ch == '"' || ch == '\'') {
        quote = ch;
      } else if (ch == '[' || ch == '{') {
        ++depth;
      } else if (ch == ']' || ch == '}') {
        if (--depth == 0) return {b, i + 1};
      }
    }
    return {b, b + 1};
  }
  if (!n.IsScalar()) return {b, b + 1};
  if (c == '"' || c == '\'') {
    for (std::uint32_t i = b + 1; i < t.size() && t[i] != '\n'; ++i)
      if (t[i] == c) return {b, i + 1};
    return {b, b + 1};
  }
  while (e < t.size()) {
    char ch = t[e];
    if (ch == '\n' || ch == ',' || ch == ']' || ch == '}') break;
    if (ch == '#' && e > b && t[e - 1] == ' ') break;
    if (ch == ':' && (e + 1 >= t.size() || t[e + 1] == ' ' || t[e + 1] == '\n')) break;
    ++e;
  }
  while (e > b && t[e - 1] == ' ') --e;
  return {b, std::max(e, b + 1)};
}

std::optional<YAML::Node> YamlReader::load_document(const std::string& kind,
                                                    const std::string& format_name,
                                                    const std::string& needs) {
  YAML::Node root;
  try {
    root = YAML::Load(file_->text());
  } catch (const YAML::ParserException& e) {
    diags_.error(file_, Span{offset(e.mark), offset(e.mark)}, "invalid YAML: " + e.msg);
    return std::nullopt;
  }
  if (!root || root.IsNull()) {
    diags_.error(file_, {}, "the " + kind + " file is empty; it needs at least " + needs);
    return std::nullopt;
  }
  if (root.IsMap()) {
    YAML::Node f = root["format"];
    if (f && f.IsScalar() && f.Scalar() != format_name) {
      error(f, "format is '" + f.Scalar() + "'; a vrpc " + kind + " says 'format: " + format_name +
                   "'");
      return std::nullopt;
    }
  }
  return root;
}

Diagnostic& YamlReader::error(const YAML::Node& n, std::string msg) {
  return diags_.error(file_, span(n), std::move(msg));
}

void YamlReader::note(Diagnostic& d, const Span& where, std::string msg) {
  Diagnostic n;
  n.severity = Severity::kNote;
  n.message = std::move(msg);
  n.file = file_;
  n.span = where;
  d.notes.push_back(std::move(n));
}

std::optional<Fields> YamlReader::fields(const YAML::Node& n, const std::string& what,
                                         const std::vector<std::string>& allowed) {
  if (!n.IsMap()) {
    error(n, what + " must be a mapping of keys to values");
    return std::nullopt;
  }
  Fields fs{n, {}};
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (!it->first.IsScalar()) {
      error(it->first, "keys of " + what + " must be plain names");
      continue;
    }
    std::string key = it->first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string close = closest_match(key, allowed);
      std::string msg = "unknown key '" + key + "' in " + what;
      msg += close.empty() ? "; keys here are " + join_names(allowed)
                           : "; did you mean '" + close + "'?";
      error(it->first, msg);
      continue;
    }
    if (const Field* prev = fs.get(key)) {
      Diagnostic& d = error(it->first, "duplicate key '" + key + "' in " + what);
      note(d, span(prev->key_node), "first given here");
      continue;
    }
    fs.entries.push_back({key, it->first, it->second});
  }
  return fs;
}

const Field* YamlReader::require(const Fields& fs, const std::string& key,
                                 const std::string& what) {
  const Field* f = fs.get(key);
  if (!f) error(fs.node, what + " needs a '" + key + "'");
  return f;
}

std::optional<double> YamlReader::number(const YAML::Node& n, const std::string& what) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if (!s.empty() && end == s.c_str() + s.size()) {
      if (std::isfinite(v)) return v;
      error(n, what + " must be a finite number, got '" + s + "'");
      return std::nullopt;
    }
    error(n, what + " must be a number, got '" + s + "'");
    return std::nullopt;
  }
  error(n, what + " must be a number");
  return std::nullopt;
}

std::optional<double> YamlReader::positive(const YAML::Node& n, const std::string& what) {
  std::optional<double> v = number(n, what);
  if (v && *v <= 0) {
    error(n, what + " must be positive, got " + n.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<long> YamlReader::integer(const YAML::Node& n, const std::string& what) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    char* end = nullptr;
    long v = std::strtol(s.c_str(), &end, 10);
    if (!s.empty() && end == s.c_str() + s.size()) return v;
    error(n, what + " must be an integer, got '" + s + "'");
    return std::nullopt;
  }
  error(n, what + " must be an integer");
  return std::nullopt;
}

std::optional<bool> YamlReader::boolean(const YAML::Node& n, const std::string& what) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True") return true;
    if (s == "false" || s == "False") return false;
    error(n, what + " must be true or false, got '" + s + "'");
    return std::nullopt;
  }
  error(n, what + " must be true or false");
  return std::nullopt;
}

std::optional<std::string> YamlReader::string(const YAML::Node& n, const std::string& what) {
  if (n.IsScalar() && !n.Scalar().empty()) return n.Scalar();
  error(n, what + " must be a non-empty string");
  return std::nullopt;
}

bool YamlReader::sequence(const YAML::Node& n, const std::string& what) {
  if (n.IsSequence()) return true;
  if (n.IsNull()) return false;  // `key:` with nothing after it: an empty list
  error(n, what + " must be a list");
  return false;
}

std::optional<std::vector<double>> YamlReader::numbers(const YAML::Node& n, const std::string& what,
                                                       std::size_t count,
                                                       const std::string& shape) {
  if (!n.IsSequence() || n.size() != count) {
    error(n, what + " must be " + shape);
    return std::nullopt;
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    std::optional<double> v = number(n[i], what);
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

std::optional<Point> YamlReader::point(const YAML::Node& n, const std::string& what) {
  auto v = numbers(n, what, 2, "a point [x, y]");
  if (!v) return std::nullopt;
  return Point{(*v)[0], (*v)[1]};
}

std::optional<Polygon> YamlReader::polygon(const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence()) {
    error(n, what + " polygon must be a list of points [x, y]");
    return std::nullopt;
  }
  Polygon poly;
  for (std::size_t i = 0; i < n.size(); ++i) {
    std::optional<Point> p = point(n[i], what + " vertex");
    if (!p) return std::nullopt;
    poly.push_back(*p);
  }
  if (poly.size() >= 2 && poly.front() == poly.back()) poly.pop_back();  // closed ring written out
  if (poly.size() < 3) {
    error(n, what + " polygon has " + std::to_string(poly.size()) +
                 " vertices; a polygon needs "
                 "at least 3");
    return std::nullopt;
  }
  for (std::size_t i = 0; i < poly.size(); ++i)
    if (poly[i] == poly[(i + 1) % poly.size()]) {
      error(n[i], what + " polygon repeats vertex (" + format_number(poly[i].x) + ", " +
                      format_number(poly[i].y) + ")");
      return std::nullopt;
    }
  SelfIntersection si = find_self_intersection(poly);
  if (si.edge_a >= 0 || !is_simple(poly)) {
    if (si.edge_a < 0) si = {0, 0, poly[0]};
    Diagnostic& d =
        error(n, what + " polygon intersects itself: edges " + std::to_string(si.edge_a + 1) +
                     " and " + std::to_string(si.edge_b + 1) + " meet at (" +
                     format_number(si.where.x) + ", " + format_number(si.where.y) + ")");
    note(d, span(n[si.edge_b]), "edge " + std::to_string(si.edge_b + 1) + " starts here");
    return std::nullopt;
  }
  double area = signed_area(poly);
  if (area == 0) {
    error(n, what + " polygon has zero area");
    return std::nullopt;
  }
  if (area < 0) std::reverse(poly.begin(), poly.end());
  return poly;
}

}  // namespace vrpc::world
