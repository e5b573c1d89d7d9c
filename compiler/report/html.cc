#include "compiler/report/html.h"

#include <cmath>
#include <cstdio>

namespace vrpc::report {

namespace {

const char* kStyle = R"css(
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1200px; color: #222;
       padding: 0 1em; }
h1 { font-size: 1.6em; margin-bottom: 0.1em; }
.subtitle { color: #666; margin-top: 0; }
section { margin: 1.5em 0; }
h2 { font-size: 1.2em; border-bottom: 1px solid #ddd; padding-bottom: 0.2em; }
svg { max-width: 100%; height: auto; }
svg.map { width: 100%; }
.figure { border: 1px solid #e5e5e5; background: #fff; padding: 4px; overflow: auto; }
table { border-collapse: collapse; font-size: 0.9em; margin: 0.5em 0; }
td, th { border: 1px solid #ddd; padding: 0.2em 0.6em; text-align: left; vertical-align: top; }
th { background: #f4f4f4; }
table.kv td:first-child { color: #555; }
code, pre { font-family: ui-monospace, monospace; font-size: 0.9em; }
pre { background: #f7f7f7; padding: 0.6em; overflow: auto; }
.legend span { display: inline-block; margin-right: 1.2em; font-size: 0.9em; }
.swatch { display: inline-block; width: 1.4em; height: 0.35em; vertical-align: middle;
          margin-right: 0.3em; }
.layers label { margin-right: 1em; font-size: 0.9em; }
polyline.hl { stroke-width: 0.16 !important; stroke-opacity: 1 !important; }
g.hl > circle, g.hl > rect, g.hl > polygon { stroke: #111; stroke-width: 0.1; }
tr.hl td { background: #fff3c4; }
.outcome-ok { color: #1e7d32; font-weight: bold; }
.outcome-bad { color: #b71c1c; font-weight: bold; }
.grid { display: flex; flex-wrap: wrap; gap: 1em; }
)css";

// Layer toggles (checkboxes with data-layer = a class name) and hover
// highlighting between table rows and map elements sharing data-subgoal.
const char* kScript = R"js(
(function () {
  'use strict';
  document.querySelectorAll('input[data-layer]').forEach(function (box) {
    box.addEventListener('change', function () {
      document.querySelectorAll('.' + box.dataset.layer).forEach(function (el) {
        el.style.display = box.checked ? '' : 'none';
      });
    });
  });
  function mark(key, on) {
    document.querySelectorAll('[data-subgoal="' + key + '"]').forEach(function (el) {
      el.classList.toggle('hl', on);
    });
  }
  document.querySelectorAll('[data-subgoal]').forEach(function (el) {
    el.addEventListener('mouseenter', function () { mark(el.dataset.subgoal, true); });
    el.addEventListener('mouseleave', function () { mark(el.dataset.subgoal, false); });
  });
})();
)js";

}  // namespace

std::string escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  return out;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s = buf;
  if (s == "-0.000") s = "0.000";
  return s;
}

std::string render(const Page& page) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<title>" + escape(page.title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n";
  h += "<body>\n<h1>" + escape(page.title) + "</h1>\n";
  if (!page.subtitle.empty()) h += "<p class=\"subtitle\">" + escape(page.subtitle) + "</p>\n";
  for (const Section& s : page.sections)
    h += "<section id=\"" + escape(s.id) + "\">\n<h2>" + escape(s.heading) + "</h2>\n" + s.body +
         "\n</section>\n";
  h += "<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  return h;
}

std::string key_value_table(const std::vector<std::pair<std::string, std::string>>& rows) {
  std::string t = "<table class=\"kv\">\n";
  for (const auto& [k, v] : rows)
    t += "<tr><td>" + escape(k) + "</td><td>" + escape(v) + "</td></tr>\n";
  return t + "</table>\n";
}

}  // namespace vrpc::report
