// Running graphviz's `dot` program to lay out and render a DOT graph.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace vrpc::report {

/// What run_dot throws: `dot` is missing, failed, or was killed. The
/// message says which and how to fix it.
struct DotError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Renders `dot_text` with `dot -T<format>` (e.g. "svg", "png") found on
/// PATH and returns its standard output (binary for png). Throws DotError
/// when `dot` is not found ("the 'dot' program of graphviz was not found
/// ..."), when it exits with a failure (with its standard error), or when
/// `format` is not one of svg, png, pdf.
std::string run_dot(std::string_view dot_text, std::string_view format);

/// `svg` as returned by `dot -Tsvg` without its XML prolog, DOCTYPE and
/// comments: starts at `<svg`, for inlining in HTML.
std::string strip_svg_prolog(std::string_view svg);

}  // namespace vrpc::report
