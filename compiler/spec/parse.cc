#include "compiler/spec/parse.h"

#include <algorithm>

#include "compiler/spec/lower.h"
#include "compiler/spec/parser.h"

namespace vrpc::spec {

namespace {

/// Diagnostics in source order (stable: same place keeps report order).
Diagnostics sorted(const Diagnostics& ds) {
  std::vector<Diagnostic> v(ds.begin(), ds.end());
  std::stable_sort(v.begin(), v.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.span.begin < b.span.begin;
  });
  Diagnostics out;
  for (Diagnostic& d : v) {
    Diagnostic& slot = d.severity == Severity::kWarning
                           ? out.warning(d.file, d.span, d.name, d.message)
                           : out.error(d.file, d.span, d.message);
    slot = std::move(d);
  }
  return out;
}

}  // namespace

FormulaParse parse_formula(std::shared_ptr<const SourceFile> src) {
  FormulaParse r;
  Diagnostics diags;
  ast::ExprPtr e = parse_expr(src, diags);
  if (e && !diags.has_errors()) r.formula = lower_formula(*e, src, diags);
  if (diags.has_errors()) r.formula = ltl::Formula();
  r.diags = sorted(diags);
  return r;
}

FormulaParse parse_formula(std::string_view text) {
  return parse_formula(std::make_shared<const SourceFile>("<formula>", std::string(text)));
}

MissionParse parse_mission(std::shared_ptr<const SourceFile> src) {
  MissionParse r;
  Diagnostics diags;
  auto file = std::make_shared<ast::File>(parse_file(src, diags));
  bool syntax_ok = !diags.has_errors();
  std::optional<Mission> m = lower_mission(file, src, diags);
  if (syntax_ok && m) r.mission = std::move(m);
  r.diags = sorted(diags);
  return r;
}

}  // namespace vrpc::spec
