// The report of a really compiled bundle, and the command's errors.
#include "compiler/report/bundle_report.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "compiler/pipeline/compile.h"
#include "compiler/world/map_loader.h"

namespace vrpc::report {
namespace {

namespace fs = std::filesystem;

const std::string kSrc = VRPC_SOURCE_DIR;

bundle::Bundle compile_hospital() {
  pipeline::CompileOptions o;
  o.spec_path = kSrc + "/specs/hospital.mission";
  o.termination = {3000, 10};
  pipeline::CompileResult r = pipeline::compile(o);
  EXPECT_EQ(r.outcome, pipeline::Outcome::kBundle) << r.explanation;
  return *r.bundle;
}

TEST(BundleReport, HospitalHasEveryExpectedElement) {
  static const bundle::Bundle b = compile_hospital();
  world::MapParse mp = world::load_map_file(kSrc + "/maps/hospital.yaml");
  ASSERT_TRUE(mp.map);
  std::string html = render(bundle_report(b, *mp.map));
  for (const char* id :
       {"summary", "map-section", "map", "lasso-prefix", "lasso-suffix", "subgoal-0",
        "automaton-section", "automaton", "nba_q0", "subgoals", "subgoal-table", "convergence",
        "plot-time", "plot-iterations", "statistics", "proposition-table", "mission-text"})
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  // Self-contained: no external resource.
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("src=\""), std::string::npos);
  for (std::size_t i = html.find("http"); i != std::string::npos; i = html.find("http", i + 1))
    EXPECT_EQ(html.compare(i, 18, "http://www.w3.org/"), 0) << html.substr(i, 60);
  // Names with braces and bars appear escaped-safe and readable.
  EXPECT_NE(html.find("doctor^{B | C}"), std::string::npos);
  // Every subgoal has a row.
  for (const bundle::Subgoal& g : b.subgoals)
    EXPECT_NE(html.find("<tr data-subgoal=\"" + std::to_string(g.index) + "\">"),
              std::string::npos);
  // One accepting state drawn as such.
  EXPECT_NE(html.find("accepting"), std::string::npos);
}

TEST(BundleReport, ConvergenceOfAnEmptyHistory) {
  bundle::PlannerInfo p;
  std::string s = convergence_plots(p);
  EXPECT_NE(s.find("id=\"plot-time\""), std::string::npos);
  EXPECT_NE(s.find("no data"), std::string::npos);
  EXPECT_NE(s.find("0 improvements recorded"), std::string::npos);
}

TEST(BundleReport, PlanOverlayClosesTheSuffix) {
  bundle::Bundle b;
  b.lasso.prefix = {{{0, 0}, 0}, {{1, 0}, 1}};
  b.lasso.suffix = {{{1, 0}, 1}, {{2, 0}, 0}, {{2, 1}, 1}};
  MapOverlay o = plan_overlay(b);
  const OverlayLine* suffix = nullptr;
  for (const OverlayLine& l : o.lines)
    if (l.id == "lasso-suffix") suffix = &l;
  ASSERT_TRUE(suffix);
  ASSERT_EQ(suffix->points.size(), 4u);
  EXPECT_EQ(suffix->points.back().x, 1);
  EXPECT_TRUE(suffix->dashed);
  std::set<std::pair<int, int>> e = plan_edges(b);
  EXPECT_TRUE(e.count({0, 1}) && e.count({1, 0}) && e.count({1, 1}));
}

/// Runs the vrpc binary; returns its exit code (or -1 when it is missing).
int run_vrpc(const std::string& args, std::string* err = nullptr) {
  std::string bin = std::string(VRPC_BINARY_DIR) + "/bin/vrpc";
  if (!fs::exists(bin)) return -1;
  fs::path errf = fs::temp_directory_path() / ("vrpc-report-err-" + std::to_string(::getpid()));
  int rc = std::system(
      ("cd '" + kSrc + "' && '" + bin + "' " + args + " >/dev/null 2>'" + errf.string() + "'")
          .c_str());
  if (err) {
    std::ifstream in(errf);
    err->assign((std::istreambuf_iterator<char>(in)), {});
  }
  fs::remove(errf);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -2;
}

TEST(ReportCommand, BadInputsExitTwoAndLeaveNoDirectory) {
  fs::path out = fs::temp_directory_path() / ("vrpc-report-bad-" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::path junk = fs::temp_directory_path() / ("vrpc-junk-" + std::to_string(::getpid()) + ".json");
  std::ofstream(junk) << "{\"format\": \"vrpc-bundle\", \"version\": 1,\n \"spec\": 3}\n";
  fs::path badlog =
      fs::temp_directory_path() / ("vrpc-bad-" + std::to_string(::getpid()) + ".jsonl");
  std::ofstream(badlog)
      << "{\"type\":\"run_start\",\"t\":0,\"format\":\"vrpc-run\",\"version\":1,"
         "\"map\":\"maps/hospital.yaml\",\"nba_hoa\":\"\"}\n{\"type\":\"pose\",\"t\":1}\n";
  struct Case {
    std::string input, expect;
  } cases[] = {
      {"specs/hospital.mission", "vrpc: specs/hospital.mission:1:1: error:"},
      {junk.string(), "error: bundle field"},
      {"no/such/file.json", "vrpc: error:"},
      {badlog.string(), ":2:1: error: event on line 2: field 'at' is missing"},
  };
  for (const Case& c : cases) {
    std::string err;
    int rc = run_vrpc("report '" + c.input + "' -o '" + (out / "r").string() + "'", &err);
    if (rc == -1) GTEST_SKIP() << "the vrpc binary is not built";
    EXPECT_EQ(rc, 2) << c.input << ": " << err;
    EXPECT_NE(err.find(c.expect), std::string::npos) << c.input << ": " << err;
    EXPECT_FALSE(fs::exists(out)) << c.input;
  }
  fs::remove(junk);
  fs::remove(badlog);
}

}  // namespace
}  // namespace vrpc::report
