#include "compiler/report/write_report.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "compiler/common/atomic_write.h"

namespace vrpc::report {

void write_report(const std::string& dir, const std::string& html) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw std::runtime_error("no output directory given");
  fs::path d(dir);
  // The outermost directory this call creates (removed again on failure).
  fs::path created;
  std::error_code ec;
  for (fs::path p = fs::absolute(d, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created = p;
    if (p == p.parent_path()) break;
  }
  if (fs::exists(d, ec) && !fs::is_directory(d, ec))
    throw std::runtime_error("cannot write the report: '" + dir +
                             "' exists and is not a directory");
  fs::create_directories(d, ec);
  if (ec) throw std::runtime_error("cannot create directory '" + dir + "': " + ec.message());
  try {
    write_file_atomically((d / "index.html").string(), html);
  } catch (...) {
    if (!created.empty()) fs::remove_all(created, ec);
    throw;
  }
}

}  // namespace vrpc::report
