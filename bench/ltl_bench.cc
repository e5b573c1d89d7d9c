// bench_ltl: translates every formula of the LTL suites (paper, robotics,
// dac, families, random: one Spot-syntax formula per line in <suite>.ltl)
// and prints, per suite, the total states and edges of our automata beside
// the LTL2BA and Spot `ltl2tgba -B` sizes of reference.csv, the median and
// maximum translation time, and whether the targets are met (states <= Spot
// -B per suite, no formula over 1 s, median under 0.1 ms).
//
// Usage: bench_ltl [DIR] [--runs N] [--repeat N] [--per-formula] [--list]
//   DIR defaults to $VRPC_LTL_BENCH_DIR, else the compiled-in path.
//   Each run stays on the CPU it started on.
//   --runs N (default 5): the suites are translated N times, each time in a
//   fresh process (so every formula's time is its first translation in a
//   process, after one warm-up); a suite's median is the median of the N
//   runs' medians, its max the largest time of any run. The automata must
//   be the same in every run.
//   --repeat N: each formula's time is the best of N translations in a row.
//   --per-formula lists every formula where we have more states than Spot -B,
//   and every formula taking over 10 ms; --list prints the states, edges
//   and time of every formula (both imply --runs 1). --raw (used by --runs)
//   prints `suite k states edges ms` per formula.
// bench_ltl --formula TEXT prints the simplified formula and the automaton
// size of one formula (for investigating); with BENCH_DUMP=1 also the
// reduced TGBA and the automaton, with BENCH_DEGEN=1 the SCCs of the TGBA
// (states, marks of their edges) and the degeneralized sizes per order, with
// BENCH_EQUIV=1 the pairs of TGBA states whose formulas imply each other
// (checked by translation).
#include <sched.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/degeneralize.h"
#include "compiler/automata/ltl_to_tgba.h"
#include "compiler/automata/simulation.h"
#include "compiler/automata/text.h"
#include "compiler/automata/translate.h"
#include "compiler/ltl/formula.h"
#include "compiler/ltl/print.h"
#include "compiler/ltl/simplify.h"
#ifdef VRPC_HAVE_SPEC_PARSE
#include "compiler/spec/parse.h"
#endif

namespace {

using vrpc::ltl::Formula;

/// A minimal Spot-syntax LTL parser (the benchmark must not depend on the
/// spec front end): precedence from lowest: `<->` `->` (right), `xor`, `|`,
/// `&`, `U R W M V` (right), unary `! X F G`.
class MiniParser {
 public:
  explicit MiniParser(std::string_view s) : s_(s) {}
  Formula parse() {
    Formula f = equiv();
    skip();
    if (i_ != s_.size()) fail("trailing input");
    return f;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(what + " at column " + std::to_string(i_ + 1) +
                             " in: " + std::string(s_));
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(std::string_view t) {
    skip();
    if (s_.substr(i_, t.size()) == t) {
      // Do not split identifiers: `xor` must not be followed by a letter.
      if (std::isalpha(static_cast<unsigned char>(t.back())) && i_ + t.size() < s_.size() &&
          (std::isalnum(static_cast<unsigned char>(s_[i_ + t.size()])) || s_[i_ + t.size()] == '_'))
        return false;
      i_ += t.size();
      return true;
    }
    return false;
  }
  Formula equiv() {
    Formula a = xor_();
    if (eat("<->")) return Formula::Equiv(a, equiv());
    if (eat("->")) return Formula::Implies(a, equiv());
    return a;
  }
  Formula xor_() {
    Formula a = or_();
    while (eat("xor") || eat("^")) a = Formula::Xor(a, or_());
    return a;
  }
  Formula or_() {
    Formula a = and_();
    while (eat("||") || eat("|")) a = Formula::Or(a, and_());
    return a;
  }
  Formula and_() {
    Formula a = binary();
    while (eat("&&") || eat("&")) a = Formula::And(a, binary());
    return a;
  }
  Formula binary() {
    Formula a = unary();
    skip();
    if (eat("U")) return Formula::U(a, binary());
    if (eat("R") || eat("V")) return Formula::R(a, binary());
    if (eat("W")) return Formula::W(a, binary());
    if (eat("M")) return Formula::M(a, binary());
    return a;
  }
  Formula unary() {
    skip();
    if (eat("!") || eat("~")) return Formula::Not(unary());
    if (eat("[]")) return Formula::G(unary());
    if (eat("<>")) return Formula::F(unary());
    if (i_ < s_.size() && (s_[i_] == 'X' || s_[i_] == 'F' || s_[i_] == 'G')) {
      // An operator unless it starts a longer identifier like `Foo` (Spot
      // reads `Fp1` as F(p1), so only a following lowercase-ident is taken as
      // the operand; uppercase runs are operator chains).
      char op = s_[i_++];
      Formula a = unary();
      return op == 'X' ? Formula::X(a) : op == 'F' ? Formula::F(a) : Formula::G(a);
    }
    if (eat("(")) {
      Formula a = equiv();
      if (!eat(")")) fail("expected )");
      return a;
    }
    if (eat("true") || eat("1")) return Formula::tt();
    if (eat("false") || eat("0")) return Formula::ff();
    std::size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
      ++i_;
    if (b == i_) fail("expected a formula");
    return Formula::ap(s_.substr(b, i_ - b));
  }
  std::string_view s_;
  std::size_t i_ = 0;
};

/// Parses with the mission front end when it is built in (and checks that
/// the mini parser agrees), else with MiniParser.
Formula parse(const std::string& text) {
  Formula mini = MiniParser(text).parse();
#ifdef VRPC_HAVE_SPEC_PARSE
  auto parsed = vrpc::spec::parse_formula(text);
  if (parsed.formula) {
    if (parsed.formula != mini)
      std::fprintf(stderr, "note: parsers disagree on %s: %s vs %s\n", text.c_str(),
                   vrpc::ltl::to_string(parsed.formula).c_str(),
                   vrpc::ltl::to_string(mini).c_str());
    return parsed.formula;
  }
  std::fprintf(stderr, "note: spec parser rejects %s; using the mini parser\n", text.c_str());
#endif
  return mini;
}

struct Ref {
  int ltl2ba_states = -1, ltl2ba_edges = -1, spot_states = -1, spot_edges = -1;
};

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

int to_int(const std::string& s) {
  return s.empty() ? -1 : std::stoi(s);
}

std::map<std::string, std::vector<Ref>> read_reference(const std::string& path) {
  std::map<std::string, std::vector<Ref>> out;
  auto lines = read_lines(path);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<std::string> cols;
    std::size_t pos = 0;
    for (int c = 0; c < 7; ++c) {
      std::size_t comma = lines[k].find(',', pos);
      if (comma == std::string::npos) break;
      cols.push_back(lines[k].substr(pos, comma - pos));
      pos = comma + 1;
    }
    if (cols.size() < 7) continue;
    auto& v = out[cols[0]];
    std::size_t idx = std::stoul(cols[1]);
    if (v.size() <= idx) v.resize(idx + 1);
    v[idx] = Ref{to_int(cols[2]), to_int(cols[3]), to_int(cols[4]), to_int(cols[5])};
  }
  return out;
}

/// One formula of a suite, translated: its automaton's size and the time of
/// the translation.
struct Measured {
  long states = 0, edges = 0;
  double ms = 0;
};

/// Translates every formula of every suite in order, after a warm-up
/// translation (BuDDy's tables are allocated by the first one), each the
/// best of `repeat` (the memo tables of the simplifier then help the later
/// ones). Each suite's file is read just before its translations, each
/// formula parsed just before its own. With `list`, prints each formula's
/// line as it goes (`suite[k] states edges time`).
std::vector<std::vector<Measured>> measure(const std::string& dir,
                                           const std::vector<std::string>& suites, int repeat,
                                           bool list) {
  // On the CPU it started on: a translation moved to another core midway
  // would find that core's caches cold (what `taskset -c` does by hand).
  if (const int cpu = sched_getcpu(); cpu >= 0) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    sched_setaffinity(0, sizeof one, &one);
  }
  vrpc::automata::translate(Formula::F(Formula::ap("warm_up")));
  std::vector<std::vector<Measured>> out(suites.size());
  for (std::size_t i = 0; i < suites.size(); ++i) {
    const std::vector<std::string> formulas = read_lines(dir + "/" + suites[i] + ".ltl");
    for (std::size_t k = 0; k < formulas.size(); ++k) {
      Formula f = parse(formulas[k]);
      double best = 1e100;
      vrpc::automata::Nba a;
      for (int rep = 0; rep < repeat; ++rep) {
        auto t0 = std::chrono::steady_clock::now();
        a = vrpc::automata::translate(f);
        auto t1 = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::milli>(t1 - t0).count());
        if (best > 200) break;
      }
      out[i].push_back({static_cast<long>(a.num_states()), static_cast<long>(a.num_edges()), best});
      if (list)
        std::printf("%s[%zu] %zu %zu %.4f ms\n", suites[i].c_str(), k, a.num_states(),
                    a.num_edges(), best);
    }
  }
  return out;
}

/// `s` quoted for /bin/sh.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The measurements printed by `cmd` (a bench_ltl --raw: one line
/// `suite k states edges ms` per formula); empty when it fails or misses a
/// formula.
std::vector<std::vector<Measured>> read_raw(const std::string& cmd,
                                            const std::vector<std::vector<std::string>>& formulas) {
  std::vector<std::vector<Measured>> out(formulas.size());
  for (std::size_t i = 0; i < formulas.size(); ++i) out[i].resize(formulas[i].size());
  std::vector<std::vector<bool>> seen(formulas.size());
  for (std::size_t i = 0; i < formulas.size(); ++i) seen[i].assign(formulas[i].size(), false);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {};
  std::size_t i = 0, k = 0;
  Measured m;
  while (std::fscanf(p, "%zu %zu %ld %ld %lf", &i, &k, &m.states, &m.edges, &m.ms) == 5)
    if (i < out.size() && k < out[i].size()) out[i][k] = m, seen[i][k] = true;
  if (pclose(p) != 0) return {};
  for (const auto& v : seen)
    if (std::find(v.begin(), v.end(), false) != v.end()) return {};
  return out;
}

int bench_main(int argc, char** argv) {
  std::string dir = VRPC_LTL_BENCH_DIR;
  if (const char* e = std::getenv("VRPC_LTL_BENCH_DIR")) dir = e;
  bool per_formula = false, list_all = false, raw = false;
  int repeat = 1, runs = 5;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--per-formula")
      per_formula = true;
    else if (a == "--list")
      list_all = true;
    else if (a == "--formula" && i + 1 < argc) {
      Formula f = parse(argv[++i]);
      Formula g = vrpc::ltl::simplify(f);
      vrpc::automata::Nba b = vrpc::automata::translate(f);
      std::printf("%s\n%s\n%zu states %zu edges\n", vrpc::ltl::to_string(f).c_str(),
                  vrpc::ltl::to_string(g).c_str(), b.num_states(), b.num_edges());
      using namespace vrpc::automata;
      Tgba t = scc_filter(ltl_to_tgba(g));
      std::printf("TGBA %zu states %u sets", t.num_states(), t.num_sets);
      t = scc_filter(reverse_simulation(direct_simulation(t)));
      std::printf(", after simulation %zu states\n", t.num_states());
      if (std::getenv("BENCH_DEGEN")) {
        Tgba d = scc_filter(direct_simulation(scc_filter(ltl_to_tgba(g))));
        SccInfo info = compute_sccs(d);
        std::printf("direct-sim TGBA %zu states %u sets, %d SCCs\n", d.num_states(), d.num_sets,
                    info.count);
        for (int c = 0; c < info.count; ++c) {
          int n = 0;
          for (StateId q = 0; q < d.num_states(); ++q) n += info.scc_of[q] == c;
          std::set<Marks> ms;
          for (StateId q = 0; q < d.num_states(); ++q)
            for (const TgbaEdge& e : d.out[q])
              if (info.scc_of[q] == c && info.scc_of[e.dst] == c) ms.insert(e.acc);
          std::printf("  scc %d: %d states, marks", c, n);
          for (Marks m : ms) std::printf(" %llx", static_cast<unsigned long long>(m));
          std::printf("\n");
        }
        std::vector<unsigned> o;
        for (unsigned i = 0; i < d.num_sets; ++i) o.push_back(i);
        std::vector<unsigned> ro(o.rbegin(), o.rend());
        Nba n1 = degeneralize(d, o), n2 = degeneralize(d, ro);
        std::printf("degen: order %zu reversed %zu", n1.num_states(), n2.num_states());
        if (auto n3 = degeneralize_per_scc(d)) std::printf(" per-scc %zu", n3->num_states());
        std::printf("\n");
      }
      if (std::getenv("BENCH_EQUIV")) {
        // Pairs of states of the reduced TGBA whose formulas are equivalent.
        std::vector<Formula> sf;
        for (const std::string& nm : t.names) sf.push_back(parse(nm));
        for (std::size_t i = 0; i < sf.size(); ++i)
          for (std::size_t j = i + 1; j < sf.size(); ++j) {
            bool ij = translate(Formula::And(sf[i], Formula::Not(sf[j]))).num_edges() == 0;
            bool ji = translate(Formula::And(sf[j], Formula::Not(sf[i]))).num_edges() == 0;
            if (ij || ji) std::printf("  %zu %s %zu\n", i, ij && ji ? "==" : ij ? "=>" : "<=", j);
          }
        for (std::size_t i = 0; i < sf.size(); ++i)
          std::printf("  %zu: %s\n", i, t.names[i].c_str());
      }
      if (std::getenv("BENCH_DUMP")) {
        for (StateId q = 0; q < t.num_states(); ++q)
          for (const TgbaEdge& e : t.out[q])
            std::printf("  %u -> %u [%s] {%llx}\n", q, e.dst, bdd_to_string(e.guard).c_str(),
                        static_cast<unsigned long long>(e.acc));
        std::printf("%s", to_text(b).c_str());
      }
      return 0;
    } else if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--runs" && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--raw")
      raw = true;
    else
      dir = a;
  }
  if (list_all || per_formula || raw) runs = 1;
  const std::vector<std::string> suites = {"paper", "robotics", "dac", "families", "random"};
  auto ref = read_reference(dir + "/reference.csv");
  // measured[run][suite][k]: in this process for one run, else one fresh
  // process per run (each with its own first translations).
  std::vector<std::vector<std::vector<Measured>>> measured;
  std::vector<std::vector<std::string>> formulas;
  if (runs == 1) {
    measured.push_back(measure(dir, suites, repeat, list_all));
    for (const std::string& suite : suites)
      formulas.push_back(read_lines(dir + "/" + suite + ".ltl"));
  } else {
    for (const std::string& suite : suites)
      formulas.push_back(read_lines(dir + "/" + suite + ".ltl"));
    // This executable (a shell would take /proc/self/exe for itself).
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    for (int run = 0; run < runs; ++run) {
      const std::string cmd = shell_quote(self) + " --raw --repeat " +
                              std::to_string(repeat) + " " + shell_quote(dir);
      measured.push_back(read_raw(cmd, formulas));
      if (measured.back().empty()) {
        std::fprintf(stderr, "bench_ltl: run %d failed: %s\n", run + 1, cmd.c_str());
        return 2;
      }
    }
  }
  if (raw) {
    for (std::size_t i = 0; i < formulas.size(); ++i)
      for (std::size_t k = 0; k < formulas[i].size(); ++k) {
        const Measured& m = measured[0][i][k];
        std::printf("%zu %zu %ld %ld %.6f\n", i, k, m.states, m.edges, m.ms);
      }
    return 0;
  }
  // The automata must not depend on the run.
  for (std::size_t run = 1; run < measured.size(); ++run)
    for (std::size_t i = 0; i < formulas.size(); ++i)
      for (std::size_t k = 0; k < formulas[i].size(); ++k)
        if (measured[run][i][k].states != measured[0][i][k].states ||
            measured[run][i][k].edges != measured[0][i][k].edges) {
          std::fprintf(stderr, "bench_ltl: %s[%zu] differs between runs 1 and %zu\n",
                       suites[i].c_str(), k, run + 1);
          return 2;
        }
  std::printf("%-9s %4s | %7s %7s | %7s %7s | %7s %7s | %9s %9s | %s\n", "suite", "n", "states",
              "edges", "ltl2ba", "edges", "spot-B", "edges", "median_ms", "max_ms", "target");
  bool all_met = true;
  std::vector<std::string> bigger;
  std::string spread;  // the range of each suite's per-run medians
  for (std::size_t i = 0; i < formulas.size(); ++i) {
    const char* suite = suites[i].c_str();
    const auto& r = ref[suite];
    long st = 0, ed = 0, l2s = 0, l2e = 0, sps = 0, spe = 0, st70 = 0, sps70 = 0;
    for (std::size_t k = 0; k < formulas[i].size(); ++k) {
      const Measured& m = measured[0][i][k];
      const long s = m.states, e = m.edges;
      st += s;
      ed += e;
      Ref rf = k < r.size() ? r[k] : Ref{};
      if (rf.spot_states >= 0) sps += rf.spot_states, spe += rf.spot_edges;
      if (rf.ltl2ba_states >= 0) {
        l2s += rf.ltl2ba_states, l2e += rf.ltl2ba_edges;
        st70 += s;
        if (rf.spot_states >= 0) sps70 += rf.spot_states;
      }
      if (per_formula && m.ms > 10)
        bigger.push_back(std::string(suite) + "[" + std::to_string(k) + "] slow " +
                         std::to_string(m.ms) + " ms, " + std::to_string(s) +
                         " states: " + formulas[i][k]);
      if (per_formula && rf.spot_states >= 0 && s > rf.spot_states)
        bigger.push_back(std::string(suite) + "[" + std::to_string(k) + "] ours " +
                         std::to_string(s) + " spot " + std::to_string(rf.spot_states) + ": " +
                         formulas[i][k]);
    }
    // The median of each run (the upper one for an even count), then the
    // median of those; the largest time of any run.
    std::vector<double> medians;
    double mx = 0;
    for (const auto& run : measured) {
      std::vector<double> sorted;
      for (const Measured& m : run[i]) sorted.push_back(m.ms);
      std::sort(sorted.begin(), sorted.end());
      medians.push_back(sorted.empty() ? 0 : sorted[sorted.size() / 2]);
      if (!sorted.empty()) mx = std::max(mx, sorted.back());
    }
    std::sort(medians.begin(), medians.end());
    const double median = medians[medians.size() / 2];
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s %.4f-%.4f", spread.empty() ? "" : ", ", suite,
                  medians.front(), medians.back());
    spread += buf;
    bool states_ok = st <= sps, max_ok = mx < 1000, median_ok = median < 0.1;
    bool met = states_ok && max_ok && median_ok;
    std::string note = std::string("states ") + (states_ok ? "met" : "NOT met") + ", max " +
                       (max_ok ? "met" : "NOT met") + ", median " + (median_ok ? "met" : "NOT met");
    if (std::string(suite) == "robotics") {
      bool met70 = st70 <= sps70;
      note += " (all " + std::to_string(formulas[i].size()) + ": " + std::to_string(st) +
              " vs " + std::to_string(sps) + "; on the " + std::to_string(r.size() - 2) +
              " with LTL2BA values: " + std::to_string(st70) + " vs " + std::to_string(sps70) +
              (met70 ? " met)" : " NOT met)");
    }
    all_met = all_met && met;
    std::printf("%-9s %4zu | %7ld %7ld | %7ld %7ld | %7ld %7ld | %9.4f %9.3f | %s\n", suite,
                formulas[i].size(), st, ed, l2s, l2e, sps, spe, median, mx, note.c_str());
  }
  if (runs > 1)
    std::printf("median of %d runs, each in a fresh process; per-run medians (ms): %s\n", runs,
                spread.c_str());
  for (const auto& b : bigger) std::printf("%s\n", b.c_str());
  if (std::getenv("VRPC_BDD_STATS")) {
    bddStat bs;
    bdd_stats(&bs);
    std::fprintf(stderr, "bdd: produced %ld nodes, table %d, free %d, vars %d, cache %d, gc %d\n",
                 bs.produced, bs.nodenum, bs.freenodes, bs.varnum, bs.cachesize, bs.gbcnum);
  }
  return all_met ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return bench_main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ltl: %s\n", e.what());
    return 2;
  }
}
