// A parsed and lowered mission: what the rest of the compiler consumes.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/common/source.h"
#include "compiler/ltl/formula.h"
#include "compiler/spec/ast.h"

namespace vrpc::spec {

/// A top-level conjunct of the task, as written (a `$name` use is one conjunct).
struct Conjunct {
  ltl::Formula formula;  ///< the lowered conjunct
  Span span;             ///< where it is written (parentheses included)
};

/// A `let name = formula` definition.
struct Definition {
  std::string name;      ///< without the `$`
  Span name_span;        ///< the name after `let`
  Span span;             ///< the whole item
  ltl::Formula formula;  ///< lowered, earlier definitions expanded
  std::size_t uses = 0;  ///< number of `$name` uses in the file
};

/// A mission file, checked and lowered.
struct Mission {
  std::shared_ptr<const SourceFile> source;  ///< the text it came from
  std::string name;                          ///< mission name (declared, or the file stem)
  std::optional<std::string> map;  ///< map reference as written (relative to the spec's directory)
  Span map_span;                   ///< the quoted map path (empty when there is none)
  ltl::Formula task;               ///< the lowered task formula (definitions expanded)
  Span task_span;                  ///< the task's formula as written
  std::vector<Conjunct>
      conjuncts;  ///< top-level conjuncts of the task, in source order, duplicates kept
  std::vector<Definition> definitions;      ///< in source order
  std::shared_ptr<const ast::File> syntax;  ///< the tree as written (for the formatter)
};

}  // namespace vrpc::spec
