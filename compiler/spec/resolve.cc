#include "compiler/spec/resolve.h"

#include <algorithm>
#include <set>

namespace vrpc::spec {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "(none)" : out;
}

class Resolver {
 public:
  Resolver(const Mission& m, const NameTable& n, Diagnostics& d) : m_(m), n_(n), d_(d) {
    for (const auto& [c, k] : n.classes) classes_.push_back(c);
  }

  void expr(const ast::Expr& e, bool in_binding) {
    switch (e.kind) {
      case ast::ExprKind::kName: name(e, in_binding); return;
      case ast::ExprKind::kObject:
        object_class(e);
        for (const auto& k : e.kids) expr(*k, true);
        return;
      default:
        for (const auto& k : e.kids) expr(*k, in_binding);
    }
  }

 private:
  bool is_region(const std::string& s) const {
    return std::find(n_.regions.begin(), n_.regions.end(), s) != n_.regions.end();
  }
  const std::pair<std::string, std::size_t>* cls(const std::string& s) const {
    for (const auto& c : n_.classes)
      if (c.first == s) return &c;
    return nullptr;
  }

  void suggest(Diagnostic& d, const std::string& word, const std::vector<std::string>& pool) {
    std::string hint = closest_match(word, pool);
    if (hint.empty()) return;
    Diagnostic note;
    note.severity = Severity::kNote;
    note.message = "did you mean '" + hint + "'?";
    note.file = d.file;
    note.span = d.span;
    d.notes.push_back(note);
  }

  void name(const ast::Expr& e, bool in_binding) {
    if (in_binding) {
      if (is_region(e.name)) return;
      std::string msg = cls(e.name)
                            ? "'" + e.name + "' is an object class; a binding names regions only (" +
                                  join(n_.regions) + ")"
                            : "no region named '" + e.name + "'; regions are " + join(n_.regions);
      suggest(d_.error(m_.source, e.op_span, msg), e.name, n_.regions);
      return;
    }
    if (is_region(e.name)) return;
    if (const auto* c = cls(e.name)) {
      no_instance(e, *c);
      return;
    }
    std::vector<std::string> all = n_.regions;
    all.insert(all.end(), classes_.begin(), classes_.end());
    suggest(d_.error(m_.source, e.op_span,
                     "unknown name '" + e.name + "'; regions are " + join(n_.regions) +
                         "; object classes are " + join(classes_)),
            e.name, all);
  }

  void object_class(const ast::Expr& e) {
    if (const auto* c = cls(e.name)) {
      no_instance(e, *c);
      return;
    }
    std::string msg = is_region(e.name)
                          ? "'" + e.name + "' is a region; a binding superscript goes on an object class (" +
                                join(classes_) + ")"
                          : "no object class named '" + e.name + "'; object classes are " +
                                join(classes_);
    suggest(d_.error(m_.source, e.op_span, msg), e.name, classes_);
  }

  void no_instance(const ast::Expr& e, const std::pair<std::string, std::size_t>& c) {
    if (c.second > 0 || !warned_.insert(c.first).second) return;
    d_.warning(m_.source, e.op_span, "no-instance",
               "the map has no known instance of '" + c.first +
                   "': its subgoals will rely on exploration");
  }

  const Mission& m_;
  const NameTable& n_;
  Diagnostics& d_;
  std::vector<std::string> classes_;
  std::set<std::string> warned_;
};

}  // namespace

Diagnostics resolve_names(const Mission& m, const NameTable& names) {
  Diagnostics d;
  if (!m.syntax) return d;
  Resolver r(m, names, d);
  for (const ast::Item& item : m.syntax->items)
    if ((item.kind == ast::ItemKind::kLet || item.kind == ast::ItemKind::kTask) && item.formula)
      r.expr(*item.formula, false);
  return d;
}

}  // namespace vrpc::spec
