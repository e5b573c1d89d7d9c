// The run's event log: one JSON object per line (JSONL), written and flushed
// event by event, so a run killed mid-way leaves a valid log up to its last
// line. docs/EVENTLOG.md lists every event type and field.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vrpc::executive {

/// The `format` value of a log's first event.
inline constexpr const char* kEventLogFormat = "vrpc-run";
/// The log format version this build writes and `verify --trace` reads.
inline constexpr int kEventLogVersion = 1;

/// Appends events to a JSONL file (or keeps them in memory only).
class EventLog {
 public:
  /// A log kept in memory only (tests, Monte Carlo runs).
  EventLog() = default;
  /// A log written to `path` (truncated). Throws std::runtime_error naming
  /// the path when it cannot be opened.
  explicit EventLog(const std::string& path);
  ~EventLog();
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;

  /// Records one event at time t (seconds) of type `type` with the fields of
  /// `fields` (an object); writes and flushes its line when backed by a file.
  void emit(double t, const std::string& type, nlohmann::json fields = nlohmann::json::object());
  /// Every event emitted so far, when `keep` is on (default: on for the
  /// in-memory log, off for a file log).
  const std::vector<nlohmann::json>& events() const { return events_; }
  /// Whether events() keeps every event.
  void set_keep(bool keep) { keep_ = keep; }
  /// Events of one type, in order (requires keep).
  std::vector<nlohmann::json> of_type(const std::string& type) const;

 private:
  std::FILE* file_ = nullptr;
  bool keep_ = true;
  std::vector<nlohmann::json> events_;
};

}  // namespace vrpc::executive
