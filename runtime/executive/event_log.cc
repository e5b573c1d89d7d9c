#include "runtime/executive/event_log.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace vrpc::executive {

EventLog::EventLog(const std::string& path) : keep_(false) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_)
    throw std::runtime_error("cannot write the event log '" + path + "': " + std::strerror(errno));
}

EventLog::~EventLog() {
  if (file_) std::fclose(file_);
}

void EventLog::emit(double t, const std::string& type, nlohmann::json fields) {
  nlohmann::json e = nlohmann::json::object();
  e["t"] = std::round(t * 1000.0) / 1000.0;  // milliseconds are plenty
  e["type"] = type;
  for (auto& [k, v] : fields.items()) e[k] = std::move(v);
  if (file_) {
    std::string line = e.dump();
    line += '\n';
    std::fwrite(line.data(), 1, line.size(), file_);
    std::fflush(file_);
  }
  if (keep_) events_.push_back(std::move(e));
}

std::vector<nlohmann::json> EventLog::of_type(const std::string& type) const {
  std::vector<nlohmann::json> out;
  for (const auto& e : events_)
    if (e["type"] == type) out.push_back(e);
  return out;
}

}  // namespace vrpc::executive
