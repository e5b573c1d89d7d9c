// vrpc sim: placeholder registration until its issue lands; says so and fails.
#include "compiler/cli/cli.h"

namespace vrpc::cli {

Action register_sim(CLI::App& app, const GlobalOptions&) {
  return [] {
    print_error("'sim' is not built yet");
    return kError;
  };
}

}  // namespace vrpc::cli
