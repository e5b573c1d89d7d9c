#include "verify/trace_check.h"

#include <map>
#include <nlohmann/json.hpp>

#include "compiler/automata/guard.h"
#include "compiler/automata/hoa.h"
#include "compiler/bundle/bundle.h"

namespace vrpc::verify {

namespace {

using json = nlohmann::json;

}  // namespace

TraceCheck check_trace_file(const std::string& trace_path, const std::string& bundle_path) {
  TraceCheck out;
  std::shared_ptr<const SourceFile> log_src, bundle_src;
  try {
    log_src = SourceFile::read(trace_path);
    bundle_src = SourceFile::read(bundle_path);
  } catch (const std::exception& e) {
    out.diags.error(nullptr, Span{}, e.what());
    return out;
  }
  bundle::BundleRead br = bundle::parse_bundle(bundle_src);
  out.diags.append(br.diags);
  if (!br.bundle) return out;
  auto hoa_src = std::make_shared<const SourceFile>(bundle_path + ":nba.hoa", br.bundle->nba_hoa);
  automata::HoaParse hp = automata::parse_hoa(hoa_src);
  out.diags.append(hp.diags);
  if (!hp.nba) return out;
  const automata::Nba& nba = *hp.nba;
  const std::size_t n = nba.num_states();
  // Guards as cubes, indexed [src][dst].
  std::vector<std::vector<std::optional<automata::CubeGuard>>> guard(
      n, std::vector<std::optional<automata::CubeGuard>>(n));
  for (std::size_t q = 0; q < n; ++q)
    for (const automata::NbaEdge& e : nba.out[q])
      guard[q][e.dst] = automata::cube_guard(e.guard, nba.aps);

  // Read the events.
  std::vector<json> events;
  const std::string& text = log_src->text();
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    bool last = nl == std::string::npos;
    std::string line = text.substr(pos, last ? std::string::npos : nl - pos);
    std::uint32_t begin = static_cast<std::uint32_t>(pos);
    pos = last ? text.size() : nl + 1;
    if (line.empty()) continue;
    json e = json::parse(line, nullptr, false);
    if (e.is_discarded() || !e.is_object() || !e.contains("type") || !e.contains("t")) {
      if (last) break;  // a cut last line (noted below)
      out.diags.error(log_src, Span{begin, begin + static_cast<std::uint32_t>(line.size())},
                      "not an event: every line of a run log is a JSON object with 't' and "
                      "'type' (docs/EVENTLOG.md)");
      return out;
    }
    events.push_back(std::move(e));
  }
  TraceVerdict v;
  if (!text.empty() && text.back() != '\n')
    v.notes.push_back("the last line is cut (the run was killed?); it was ignored");
  if (events.empty() || events.front()["type"] != "run_start") {
    out.diags.error(log_src, Span{0, 0}, "not a vrpc run log: the first event must be 'run_start'");
    return out;
  }
  const json& start = events.front();
  if (start.value("format", "") != "vrpc-run" || start.value("version", 0) != 1) {
    out.diags.error(log_src, Span{0, 0},
                    "unsupported run log: format '" + start.value("format", std::string("?")) +
                        "' version " + std::to_string(start.value("version", 0)) +
                        " (this vrpc reads vrpc-run version 1)");
    return out;
  }
  if (start.value("map_sha256", "") != br.bundle->map.sha256 ||
      start.value("nba_hoa", "") != br.bundle->nba_hoa) {
    out.diags.error(nullptr, Span{},
                    "the run log '" + trace_path + "' was not made from the bundle '" +
                        bundle_path + "': its NBA or its map differ (the run's task: '" +
                        start.value("task", std::string("?")) + "')");
    return out;
  }

  // Replay: the states every run of the NBA can be in, each with the most
  // accepting visits of a run ending there (as the executive's NbaRuns).
  std::map<int, int> visits{{static_cast<int>(nba.initial), 0}};
  std::optional<std::uint64_t> letter;
  int run_state = static_cast<int>(nba.initial);
  bool fired_on_letter = false;
  const int cycles_asked = start.value("cycles", 1);
  // The executed run reads every letter: when no transition fired on the
  // previous letter (and the run did not switch), it stayed, so the
  // self-loop must allow it.
  auto check_stay = [&](const std::string& when) {
    if (!letter || fired_on_letter) return;
    const auto& self = guard[run_state][run_state];
    if (!self || !self->holds(*letter))
      v.violations.push_back("before the label " + when + ", the run stayed in state " +
                             std::to_string(run_state) + " on a letter its self-loop refuses");
  };
  auto state_ok = [&](int q) { return q >= 0 && static_cast<std::size_t>(q) < n; };
  for (const json& e : events) {
    const std::string type = e["type"];
    double t = e.value("t", 0.0);
    std::string when =
        "at t=" + std::to_string(t).substr(0, std::to_string(t).find('.') + 4) + " s";
    if (type == "label") {
      std::uint64_t l = e.value("bits", std::uint64_t{0});
      std::map<int, int> next;
      for (auto [q, k] : visits)
        for (std::size_t r = 0; r < n; ++r)
          if (guard[q][r] && guard[q][r]->holds(l)) {
            int nv = k + (nba.accepting[r] ? 1 : 0);
            auto [it, fresh] = next.emplace(static_cast<int>(r), nv);
            if (!fresh) it->second = std::max(it->second, nv);
          }
      check_stay(when);
      if (next.empty())
        v.violations.push_back("the label " + when + " (" + e.value("label", std::string("?")) +
                               ") leaves no run of the NBA a transition");
      visits = std::move(next);
      letter = l;
      fired_on_letter = false;
      ++v.letters;
    } else if (type == "transition") {
      ++v.transitions;
      int from = e.value("from", -1), to = e.value("to", -1);
      if (!state_ok(from) || !state_ok(to)) {
        v.violations.push_back("transition " + when + ": state out of range");
        continue;
      }
      if (from != run_state)
        v.violations.push_back("transition " + when + " starts in state " + std::to_string(from) +
                               " but the run was in state " + std::to_string(run_state));
      if (!letter) {
        v.violations.push_back("transition " + when + " fired before any label was observed");
      } else if (fired_on_letter) {
        v.violations.push_back("transition " + when + " is a second transition on one letter");
      } else if (!guard[from][to]) {
        v.violations.push_back("transition " + when + " " + std::to_string(from) + " -> " +
                               std::to_string(to) + " is not an edge of the NBA");
      } else if (!guard[from][to]->holds(*letter)) {
        v.violations.push_back("transition " + when + " " + std::to_string(from) + " -> " +
                               std::to_string(to) +
                               " fired without an observed label: its "
                               "guard does not hold on the label observed then (" +
                               e.value("label", std::string("?")) + ")");
      }
      fired_on_letter = true;
      run_state = to;
    } else if (type == "switch") {
      // The executive follows another run of the NBA on the same word.
      int to = e.value("to", -1);
      if (!state_ok(to) || !visits.count(to))
        v.violations.push_back("switch " + when + " to state " + std::to_string(to) +
                               ", which no run of the NBA on the word read so far is in");
      else
        run_state = to, fired_on_letter = true;
    } else if (type == "outcome") {
      v.outcome = e.value("outcome", "");
    }
  }
  // A cut log may have lost the transition of its last letter.
  if (!v.outcome.empty()) check_stay("at the end");
  v.final_state = run_state;
  for (auto [q, k] : visits) v.reachable.insert(q);
  v.accepting_visits = visits.count(run_state) ? visits[run_state] : 0;
  for (auto [q, k] : visits) {
    if (!nba.accepting[q] || !guard[q][q]) continue;
    if (guard[q][q]->is_true()) v.good_prefix = true;
    if (letter && guard[q][q]->holds(*letter)) v.hold = true;
  }
  if (v.outcome == "completed" && !v.hold &&
      !(cycles_asked > 0 && v.accepting_visits >= 1 + cycles_asked))
    v.violations.push_back(
        "the log says 'completed' but the executed run neither reached an accepting state whose "
        "self-loop holds on its last letter nor made " +
        std::to_string(1 + cycles_asked) + " accepting visits (it made " +
        std::to_string(v.accepting_visits) + ")");
  out.verdict = std::move(v);
  return out;
}

}  // namespace vrpc::verify
