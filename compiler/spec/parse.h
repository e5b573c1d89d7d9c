// Public entry points of the mission language: parse a formula or a
// mission file into lowered LTL formulas plus located diagnostics.
// The language is defined in grammar/mission.ebnf; grammar/README.md lists
// every diagnostic.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "compiler/common/diagnostic.h"
#include "compiler/ltl/formula.h"
#include "compiler/spec/mission.h"

namespace vrpc::spec {

/// A parsed bare formula.
struct FormulaParse {
  ltl::Formula formula;  ///< null when there are errors
  Diagnostics diags;     ///< errors (and nothing else) found
};

/// Parses a bare LTL formula in any notation (Spot, LTL2BA/Promela,
/// Unicode, mixed). Definitions (`$name`) are errors here; `mission`,
/// `map`, `let`, `task` are plain names.
FormulaParse parse_formula(std::shared_ptr<const SourceFile> src);
/// Same, for a string; diagnostics name the source "<formula>".
FormulaParse parse_formula(std::string_view text);

/// A parsed mission file.
struct MissionParse {
  std::optional<Mission> mission;  ///< empty when there are errors
  Diagnostics diags;               ///< errors and warnings, in source order
};

/// Parses, checks and lowers a mission file. Warnings (named, e.g.
/// `unused-definition`) do not prevent the mission from being returned.
MissionParse parse_mission(std::shared_ptr<const SourceFile> src);

/// Canonical text of a mission file (comments kept); see format.h.
/// format(parse(format(x))) == format(x).
std::string format_mission(const Mission& m);

}  // namespace vrpc::spec
