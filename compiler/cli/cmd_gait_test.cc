// vrpc gait-test: placeholder registration until its issue lands; says so and fails.
#include "compiler/cli/cli.h"

namespace vrpc::cli {

Action register_gait_test(CLI::App& app, const GlobalOptions&) {
  return [] {
    print_error("'gait-test' is not built yet");
    return kError;
  };
}

}  // namespace vrpc::cli
