// Writing a report directory so that a reader never sees half a report.
#pragma once

#include <string>

namespace vrpc::report {

/// Writes `html` as DIR/index.html: creates DIR (and its parents) when
/// missing, writes the file to a temporary next to it and renames it into
/// place. On failure throws std::runtime_error naming the path, and removes
/// the directories this call created, so no half-made output is left.
void write_report(const std::string& dir, const std::string& html);

}  // namespace vrpc::report
