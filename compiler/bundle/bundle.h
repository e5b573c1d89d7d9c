// The mission bundle: everything the compiler decided, versioned, with the
// hashes of its inputs (docs/BUNDLE.md, docs/bundle.schema.json).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/common/diagnostic.h"

namespace vrpc::bundle {

/// The `format` value of every bundle.
inline constexpr const char* kFormatName = "vrpc-bundle";
/// The version this build writes and reads.
inline constexpr int kFormatVersion = 1;

/// An input file and its digest.
struct InputFile {
  std::string path;    ///< as given on the command line
  std::string sha256;  ///< hex digest of its bytes
};

/// A proposition of the task.
struct Proposition {
  std::string name;           ///< canonical name (`doctor^{B | C}`, `A`)
  std::string kind;           ///< "region" or "object"
  std::string object_class;   ///< objects: the class
  std::string binding;        ///< bound objects: the region formula (Spot syntax); else ""
};

/// A planar point in the bundle.
struct XY {
  double x = 0;  ///< metres
  double y = 0;  ///< metres
};

/// A lasso waypoint with the NBA state reached there.
struct Step {
  XY at;       ///< position
  int q = 0;   ///< NBA state
};

/// The planned lasso.
struct Lasso {
  std::vector<Step> prefix;  ///< start → accepting state
  std::vector<Step> suffix;  ///< cycle (closes back to suffix[0])
  double prefix_cost = 0;    ///< metres
  double suffix_cost = 0;    ///< metres, closing segment included
  double cost = 0;           ///< prefix + beta·suffix
  double beta = 1;           ///< suffix weight used
};

/// What a subgoal goes to.
struct Target {
  std::string kind;          ///< "region", "instance", "explore" or "none" (only negations / hold)
  std::string name;          ///< region name or instance id
  std::string object_class;  ///< instances: the class
  XY position;               ///< region: the planned entry point; instance: its prior position
};

/// One NBA edge a subgoal takes, with the letter of the lasso's word that
/// takes it (docs/BUNDLE.md, "Subgoals").
struct FiredEdge {
  int from = 0;       ///< NBA source state
  int to = 0;         ///< NBA destination state
  std::string guard;  ///< the cube of the edge's guard that the letter satisfies (Spot syntax)
  int letter = 0;     ///< the letter's index in the lasso's word u·v (0 is L(start))
  XY at;              ///< where that letter is read
};

/// One reach subgoal (compiler/planner/decompose.h).
struct Subgoal {
  int index = 0;                          ///< 0-based, execution order
  std::string phase;                      ///< "prefix" or "suffix"
  int from = 0;                           ///< NBA source state
  int to = 0;                             ///< NBA target state
  std::vector<std::pair<int, int>> edges; ///< NBA edges fired at the target
  /// The cube the label read at `locate` satisfies: the cube of the first
  /// edge fired there (Spot syntax; `1` for a hold subgoal).
  std::string guard;
  /// Every edge taken, in order, with its letter (empty in bundles written
  /// before the field existed; `edges` lists the same pairs).
  std::vector<FiredEdge> fired;
  std::vector<Target> targets;            ///< what makes the guard true (one per positive proposition)
  std::vector<std::string> avoid;         ///< propositions to keep false on the way (self-loop of `from`)
  bool must_fire_immediately = false;     ///< `from` has no self-loop
  XY start;                               ///< where it begins
  XY locate;                              ///< where the firing label is read
  std::vector<XY> path;                   ///< planned waypoints start → locate
  bool relies_on_exploration = false;     ///< a target class has no known instance
};

/// Planner metadata.
struct PlannerInfo {
  std::string name = "TL-RRT*";           ///< algorithm
  std::string status;                     ///< exact | timeout | infeasible
  std::map<std::string, double> params;   ///< every declared parameter
  std::map<std::string, double> stats;    ///< counters (iterations, seconds, nodes, ...)
  std::vector<std::vector<double>> history;  ///< [iteration, seconds, cost] per improvement
};

/// A whole bundle.
struct Bundle {
  std::string format = kFormatName;  ///< always kFormatName
  int version = kFormatVersion;      ///< format version
  std::string generator;             ///< "vrpc 0.1.0"
  InputFile spec;                    ///< the mission file
  std::string spec_text;             ///< its text, verbatim
  InputFile map;                     ///< the map file
  std::string task;                  ///< the task formula (Spot syntax)
  std::vector<Proposition> propositions;  ///< in the NBA's AP order
  std::string nba_hoa;               ///< the NBA (HOA v1)
  Lasso lasso;                       ///< the plan
  std::vector<Subgoal> subgoals;     ///< the plan cut into reach subgoals
  PlannerInfo planner;               ///< how it was found
};

/// The JSON text of a bundle (stable key order, 2-space indent).
std::string to_json(const Bundle& b);

/// Result of reading a bundle.
struct BundleRead {
  std::optional<Bundle> bundle;  ///< empty on errors
  Diagnostics diags;             ///< located JSON errors, schema errors by field path
};

/// Parses and validates a bundle (format name, version, every required field
/// and its type).
BundleRead parse_bundle(std::shared_ptr<const SourceFile> src);

/// Writes a bundle atomically (temporary + rename); throws std::runtime_error.
void write_bundle(const std::string& path, const Bundle& b);

}  // namespace vrpc::bundle
