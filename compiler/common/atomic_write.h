// Writing output files so that a reader never sees a half-written one.
#pragma once

#include <string>
#include <string_view>

namespace vrpc {

/// Writes `data` to `path` atomically: to a temporary file in the same
/// directory, flushed, then renamed over `path`. Throws std::runtime_error
/// naming the path on failure; the temporary is removed.
void write_file_atomically(const std::string& path, std::string_view data);

}  // namespace vrpc
