// Lowering: syntax tree -> LTL formulas, with the checks that need names
// (definitions, bindings) rather than syntax.
#pragma once

#include <memory>
#include <optional>

#include "compiler/common/diagnostic.h"
#include "compiler/ltl/formula.h"
#include "compiler/spec/ast.h"
#include "compiler/spec/mission.h"

namespace vrpc::spec {

/// Lowers a bare formula. A binding must be a Boolean formula over region
/// names (no temporal operator, no object); `$name` is an error (a bare
/// formula has no definitions). Returns null after reporting errors.
ltl::Formula lower_formula(const ast::Expr& e, const std::shared_ptr<const SourceFile>& src,
                           Diagnostics& diags);

/// Checks a mission file tree and lowers it: at most one `mission` and one
/// `map`, exactly one `task`, definitions unique, each `$name` defined by an
/// earlier `let` (the task may use any), none recursive; definitions are
/// expanded. Unused definitions give the warning `unused-definition`.
/// Returns nothing when there were errors.
std::optional<Mission> lower_mission(std::shared_ptr<const ast::File> file,
                                     const std::shared_ptr<const SourceFile>& src,
                                     Diagnostics& diags);

}  // namespace vrpc::spec
