// The mission-language parser: tokens -> syntax tree, with located errors.
#pragma once

#include <memory>

#include "compiler/common/diagnostic.h"
#include "compiler/spec/ast.h"

namespace vrpc::spec {

/// Deepest nesting of operators and parentheses a formula may have
/// (also after definitions are expanded); deeper input is an error, so the
/// recursive passes never run out of stack.
inline constexpr int kMaxNesting = 512;

/// Parses a mission file. Every syntax error goes to `diags`; after an
/// error the parser skips to the next line that starts with an item keyword
/// or with a name in column 1, so one run reports several errors. Items
/// whose formula failed to parse are kept with a null formula (their names
/// still count as defined). Comments are attached to items for the formatter.
ast::File parse_file(const std::shared_ptr<const SourceFile>& src, Diagnostics& diags);

/// Parses a bare formula (newlines are spaces, `mission map let task` are
/// plain names); null on error. `unicode` (optional) is set when an
/// operator was spelled in Unicode.
ast::ExprPtr parse_expr(const std::shared_ptr<const SourceFile>& src, Diagnostics& diags,
                        bool* unicode = nullptr);

}  // namespace vrpc::spec
