// bench_missions: the property test of issue 17 at scale
// (tests/pipeline/mission_property_test.cc runs a slice of it in ctest).
// Random missions (tests/support/mission_gen.h) on the three shipped maps
// are compiled with a small budget and every answer is cross-examined
// (tests/support/mission_property.h): a bundle must verify and lint clean,
// `no plan (infeasible)` must be confirmed by the map-restricted automaton
// and the reference planner. Prints per map: missions, bundles, infeasible,
// timeouts (with --reference-on-timeout: how many of those the map's
// letters rule out, and how many the reference planner solves), errors,
// disagreements (each listed), seconds.
// Exit 1 when any tool disagreed.
//
// --list-timeouts lists every timeout with what the map's letters and the
// reference planner say of it (the ones the reference solves are missions
// TL-RRT* missed within the budget).
//
//   build/bin/bench_missions [--missions N] [--iterations K] [--seed S] [--reference-on-timeout]
//                            [--list-timeouts]
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "compiler/world/map_loader.h"
#include "tests/support/mission_gen.h"
#include "tests/support/mission_property.h"

using namespace vrpc;

int main(int argc, char** argv) {
  int missions = 200;
  std::uint64_t seed = 1;
  testing::MissionCheckOptions opts;
  bool list_solved = false;  // --list-timeouts
  for (int i = 1; i < argc; ++i) {
    auto next = [&] { return i + 1 < argc ? argv[++i] : "0"; };
    if (!std::strcmp(argv[i], "--missions")) missions = std::atoi(next());
    else if (!std::strcmp(argv[i], "--iterations")) opts.iterations = std::strtoull(next(), nullptr, 10);
    else if (!std::strcmp(argv[i], "--seed")) seed = std::strtoull(next(), nullptr, 10);
    else if (!std::strcmp(argv[i], "--reference-on-timeout")) opts.reference_on_timeout = true;
    else if (!std::strcmp(argv[i], "--list-timeouts")) list_solved = opts.reference_on_timeout = true;
  }
  const std::string root = VRPC_SOURCE_DIR;
  const std::filesystem::path work = std::filesystem::temp_directory_path() / "vrpc_bench_missions";
  std::filesystem::create_directories(work);
  std::printf("random missions, %d per map, planner budget %llu iterations, generator seed %llu\n",
              missions, static_cast<unsigned long long>(opts.iterations),
              static_cast<unsigned long long>(seed));
  std::printf("%-15s %8s %8s %10s %8s %10s %9s %6s %13s %8s\n", "map", "missions", "bundles",
              "infeasible", "timeouts", "map_rules", "ref_solves", "errors", "disagreements",
              "seconds");
  int disagreements = 0;
  const char* maps[] = {"hospital", "lab", "hospital_large"};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string map_path = root + "/maps/" + maps[k] + ".yaml";
    world::MapParse mp = world::load_map_file(map_path);
    if (!mp.map) {
      std::fprintf(stderr, "%s", render_to_string(mp.diags).c_str());
      return 2;
    }
    world::World w(std::move(*mp.map));
    std::mt19937_64 rng(seed * 1000 + k);
    std::map<testing::MissionAnswer, int> count;
    int solved_timeouts = 0, ruled_out = 0, bad = 0;
    double seconds = 0;
    std::string listed;
    for (int i = 0; i < missions; ++i) {
      testing::GeneratedMission m = testing::random_mission(rng, w.names(), map_path);
      std::string spec = (work / (std::string(maps[k]) + "_" + std::to_string(i) + ".mission")).string();
      std::ofstream(spec) << m.text;
      testing::MissionCheck r = testing::check_mission(spec, w, opts);
      ++count[r.answer];
      seconds += r.seconds;
      if (r.answer == testing::MissionAnswer::kTimeout && r.map_rules_out) ++ruled_out;
      if (r.answer == testing::MissionAnswer::kTimeout && r.reference_found) ++solved_timeouts;
      if (r.answer == testing::MissionAnswer::kTimeout && list_solved)
        listed += "  " + std::string(maps[k]) + " timeout (" +
                  (r.reference_found ? "the reference solves it"
                   : r.map_rules_out ? "the map's letters rule it out"
                                     : "neither solved nor ruled out") +
                  "): " + m.task + "\n";
      if (!r.disagreements.empty()) {
        ++bad;
        listed += "  " + std::string(maps[k]) + " mission " + std::to_string(i) + ": " + m.task + "\n";
        for (const std::string& x : r.disagreements) listed += "    " + x + "\n";
      }
    }
    disagreements += bad;
    std::printf("%-15s %8d %8d %10d %8d %10s %9s %6d %13d %8.1f\n", maps[k], missions,
                count[testing::MissionAnswer::kBundle], count[testing::MissionAnswer::kInfeasible],
                count[testing::MissionAnswer::kTimeout],
                opts.reference_on_timeout ? std::to_string(ruled_out).c_str() : "-",
                opts.reference_on_timeout ? std::to_string(solved_timeouts).c_str() : "-",
                count[testing::MissionAnswer::kError], bad, seconds);
    std::fputs(listed.c_str(), stdout);
  }
  return disagreements ? 1 : 0;
}
