// The pieces of a self-contained HTML page: escaping, and a page of
// sections with inline CSS and JavaScript (no network, opens from disk).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace vrpc::report {

/// `s` with `&`, `<`, `>`, `"` and `'` replaced by entities: safe as HTML
/// or SVG text and inside double- or single-quoted attribute values.
std::string escape(std::string_view s);

/// A number for SVG coordinates: fixed, 3 decimals, no "-0.000".
std::string num(double v);

/// One section of a page.
struct Section {
  std::string id;       ///< element id of the <section>
  std::string heading;  ///< <h2> text (escaped when rendered)
  std::string body;     ///< HTML, inserted verbatim
};

/// A whole page: a title, a subtitle line, sections in order.
struct Page {
  std::string title;              ///< <title> and <h1> (escaped)
  std::string subtitle;           ///< a line under the title (escaped)
  std::vector<Section> sections;  ///< in order
};

/// The HTML document of `page`: UTF-8, inline stylesheet and script, no
/// external resource of any kind.
std::string render(const Page& page);

/// A two-column table (`<table class="kv">`) of name/value rows, both
/// escaped.
std::string key_value_table(const std::vector<std::pair<std::string, std::string>>& rows);

}  // namespace vrpc::report
