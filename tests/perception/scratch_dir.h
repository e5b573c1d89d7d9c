// Scratch directories for the perception tests that write files: one fresh
// directory per name, all removed when the test program ends.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace vrpc::perception::test_util {

/// A fresh, empty directory under the system's temporary directory, named
/// `<prefix>_<pid>_<name>`; removed (with what it holds) at program exit.
inline std::filesystem::path scratch_dir(const std::string& prefix, const std::string& name) {
  namespace fs = std::filesystem;
  struct Registry {
    std::vector<fs::path> dirs;
    ~Registry() {
      std::error_code ec;
      for (const fs::path& d : dirs) fs::remove_all(d, ec);
    }
  };
  static Registry registry;
  const fs::path d = fs::temp_directory_path() /
                     (prefix + "_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  registry.dirs.push_back(d);
  return d;
}

}  // namespace vrpc::perception::test_util
