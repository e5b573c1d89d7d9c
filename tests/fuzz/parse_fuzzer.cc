// libFuzzer harness for the mission language: no input may crash the
// parser, and whatever parses must survive format -> parse unchanged.
//   parse_mission(x) ok  =>  parse_mission(format(x)) ok, same task and
//                            definitions, and format is idempotent;
//   parse_formula(x) ok  =>  the Spot and Unicode printers' output parses
//                            back to the same formula.
// Any violation aborts (a "crash" for libFuzzer). See README.md.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "compiler/ltl/print.h"
#include "compiler/spec/parse.h"

namespace {

using vrpc::SourceFile;

[[noreturn]] void die(const char* what, const std::string& a, const std::string& b) {
  std::fprintf(stderr, "round-trip violation: %s\n--- input:\n%s\n--- got:\n%s\n", what, a.c_str(),
               b.c_str());
  std::abort();
}

void check_mission(const std::string& text) {
  auto src = std::make_shared<const SourceFile>("fuzz.mission", text);
  vrpc::spec::MissionParse r = vrpc::spec::parse_mission(src);
  (void)vrpc::render_to_string(r.diags);
  if (!r.mission) {
    if (!r.diags.has_errors()) die("no mission and no error", text, "");
    return;
  }
  if (r.diags.has_errors()) die("a mission despite errors", text, "");
  std::string f1 = vrpc::spec::format_mission(*r.mission);
  vrpc::spec::MissionParse r2 =
      vrpc::spec::parse_mission(std::make_shared<const SourceFile>("fuzz.mission", f1));
  if (!r2.mission) die("formatted text does not parse", text, f1 + "\n" + render_to_string(r2.diags));
  if (r2.mission->task != r.mission->task) die("formatting changed the task", text, f1);
  if (r2.mission->definitions.size() != r.mission->definitions.size())
    die("formatting changed the definitions", text, f1);
  for (std::size_t i = 0; i < r.mission->definitions.size(); ++i)
    if (r2.mission->definitions[i].formula != r.mission->definitions[i].formula)
      die("formatting changed a definition", text, f1);
  if (r2.mission->map != r.mission->map || r2.mission->name != r.mission->name)
    die("formatting changed the name or map", text, f1);
  std::string f2 = vrpc::spec::format_mission(*r2.mission);
  if (f2 != f1) die("format is not idempotent", f1, f2);
}

void check_formula(const std::string& text) {
  vrpc::spec::FormulaParse r = vrpc::spec::parse_formula(text);
  (void)vrpc::render_to_string(r.diags);
  if (!r.formula) {
    if (!r.diags.has_errors()) die("no formula and no error", text, "");
    return;
  }
  for (vrpc::ltl::Syntax s : {vrpc::ltl::Syntax::kSpot, vrpc::ltl::Syntax::kUnicode}) {
    std::string printed = vrpc::ltl::to_string(r.formula, s);
    vrpc::spec::FormulaParse again = vrpc::spec::parse_formula(printed);
    if (again.formula != r.formula)
      die("printed formula does not parse back", text,
          printed + "\n" + vrpc::render_to_string(again.diags));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  check_mission(text);
  check_formula(text);
  return 0;
}
