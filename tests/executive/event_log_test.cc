#include "runtime/executive/event_log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace vrpc::executive {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A run killed mid-way leaves every event emitted so far on disk: each line
// is written and flushed before emit() returns (read here while the log is
// still open).
TEST(EventLog, EachEventIsOnDiskWhenEmitReturns) {
  std::string path = std::string(VRPC_BINARY_DIR) + "/test_event_log.jsonl";
  EventLog log(path);
  log.emit(0.0, "run_start", {{"format", kEventLogFormat}});
  EXPECT_EQ(read(path), "{\"format\":\"vrpc-run\",\"t\":0.0,\"type\":\"run_start\"}\n");
  log.emit(1.23456, "pose", {{"at", {1, 2}}});
  std::string text = read(path);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  EXPECT_NE(text.find("\"t\":1.235"), std::string::npos) << text;  // millisecond resolution
  EXPECT_TRUE(log.events().empty());  // a file log keeps nothing in memory by default
}

TEST(EventLog, UnwritablePathIsAnErrorNamingIt) {
  try {
    EventLog log("/nonexistent-dir/run.jsonl");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/run.jsonl"), std::string::npos);
  }
}

TEST(EventLog, InMemoryLogKeepsEventsByType) {
  EventLog log;
  log.emit(0, "a");
  log.emit(1, "b", {{"x", 1}});
  log.emit(2, "a");
  EXPECT_EQ(log.events().size(), 3u);
  EXPECT_EQ(log.of_type("a").size(), 2u);
  EXPECT_EQ(log.of_type("b")[0]["x"], 1);
}

}  // namespace
}  // namespace vrpc::executive
