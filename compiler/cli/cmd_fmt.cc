// vrpc fmt FILE [--in-place | --check]: print a mission file in canonical form.
#include <iostream>

#include "compiler/cli/cli.h"
#include "compiler/common/atomic_write.h"

namespace vrpc::cli {

namespace {

struct FmtOptions {
  std::string file;
  bool in_place = false;
  bool check = false;
};

int run_fmt(const FmtOptions& o, const GlobalOptions& g) {
  std::shared_ptr<const SourceFile> src;
  try {
    src = SourceFile::read(o.file);
  } catch (const std::exception& e) {
    print_error(e.what());
    return kError;
  }
  spec::MissionParse p = spec::parse_mission(src);
  print_diagnostics(p.diags, g);
  if (p.diags.has_errors() || !p.mission) return kError;
  std::string text = spec::format_mission(*p.mission);
  if (o.check) {
    if (text == src->text()) return kOk;
    std::cerr << "vrpc: " << o.file << ": not in canonical form (run 'vrpc fmt --in-place')\n";
    return kNegative;
  }
  if (o.in_place) {
    if (text == src->text()) return kOk;
    return write_output(o.file, text) ? kOk : kError;
  }
  return write_output("", text) ? kOk : kError;
}

}  // namespace

Action register_fmt(CLI::App& app, const GlobalOptions& g) {
  auto o = std::make_shared<FmtOptions>();
  app.add_option("file", o->file, "Mission file (.mission)")->required();
  auto* ip = app.add_flag("-i,--in-place", o->in_place, "Rewrite the file (atomically)");
  app.add_flag("--check", o->check, "Exit 1 if the file is not in canonical form")->excludes(ip);
  app.footer("Formatting twice changes nothing. Exit: 0 success, 1 not canonical (--check), 2 error.");
  return [o, &g] { return run_fmt(*o, g); };
}

}  // namespace vrpc::cli
