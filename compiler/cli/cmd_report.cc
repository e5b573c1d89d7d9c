// vrpc report: placeholder registration until its issue lands; says so and fails.
#include "compiler/cli/cli.h"

namespace vrpc::cli {

Action register_report(CLI::App& app, const GlobalOptions&) {
  return [] {
    print_error("'report' is not built yet");
    return kError;
  };
}

}  // namespace vrpc::cli
