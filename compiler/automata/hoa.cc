#include "compiler/automata/hoa.h"

#include <algorithm>
#include <cctype>
#include <deque>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "compiler/automata/bdd_dict.h"

namespace vrpc::automata {

// ---------------------------------------------------------------- writer

namespace {

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// `guard` as a sum of products over AP indices, cubes and literals sorted.
std::string hoa_guard(const bdd& guard, const std::unordered_map<ltl::Formula, int>& index) {
  if (guard == bddtrue) return "t";
  if (guard == bddfalse) return "f";
  ltl::Formula sop = boolean_of_bdd(guard);
  std::vector<ltl::Formula> terms =
      sop.kind() == ltl::Op::kOr ? sop.children() : std::vector<ltl::Formula>{sop};
  using Cube = std::vector<std::pair<int, bool>>;  // (AP index, negated)
  std::vector<Cube> cubes;
  for (ltl::Formula t : terms) {
    std::vector<ltl::Formula> lits =
        t.kind() == ltl::Op::kAnd ? t.children() : std::vector<ltl::Formula>{t};
    Cube c;
    for (ltl::Formula l : lits) {
      bool neg = l.kind() == ltl::Op::kNot;
      ltl::Formula ap = neg ? l[0] : l;
      auto it = index.find(ap);
      if (it == index.end())
        throw std::invalid_argument("to_hoa: a guard uses proposition '" + ap.ap_name() +
                                    "', which is not in Nba::aps");
      c.emplace_back(it->second, neg);
    }
    std::sort(c.begin(), c.end());
    cubes.push_back(std::move(c));
  }
  std::sort(cubes.begin(), cubes.end());
  std::string out;
  for (std::size_t i = 0; i < cubes.size(); ++i) {
    if (i) out += " | ";
    for (std::size_t j = 0; j < cubes[i].size(); ++j) {
      if (j) out += '&';
      if (cubes[i][j].second) out += '!';
      out += std::to_string(cubes[i][j].first);
    }
  }
  return out;
}

}  // namespace

std::string to_hoa(const Nba& nba, std::string_view name) {
  std::unordered_map<ltl::Formula, int> index;
  for (std::size_t i = 0; i < nba.aps.size(); ++i) index.emplace(nba.aps[i], static_cast<int>(i));
  std::string out = "HOA: v1\n";
  if (!name.empty()) out += "name: " + quote(name) + "\n";
  out += "States: " + std::to_string(nba.num_states()) + "\n";
  if (nba.num_states() > 0) out += "Start: " + std::to_string(nba.initial) + "\n";
  out += "AP: " + std::to_string(nba.aps.size());
  for (ltl::Formula ap : nba.aps) out += " " + quote(ap.ap_name());
  out += "\nacc-name: Buchi\nAcceptance: 1 Inf(0)\n";
  out += "properties: trans-labels explicit-labels state-acc\n--BODY--\n";
  for (StateId q = 0; q < nba.num_states(); ++q) {
    out += "State: " + std::to_string(q);
    if (q < nba.names.size() && !nba.names[q].empty()) out += " " + quote(nba.names[q]);
    if (nba.accepting[q]) out += " {0}";
    out += "\n";
    for (const NbaEdge& e : nba.out[q])
      out += "[" + hoa_guard(e.guard, index) + "] " + std::to_string(e.dst) + "\n";
  }
  out += "--END--\n";
  return out;
}

// ---------------------------------------------------------------- reader

namespace {

enum class Tok { kHeader, kIdent, kInt, kString, kAlias, kBody, kEnd, kAbort, kPunct, kEof, kBad };

struct Token {
  Tok kind = Tok::kEof;
  std::string text;  ///< header name without ':', identifier, string contents, alias name, punct
  Span span;
  std::uint64_t value = 0;  ///< for kInt
};

class Lexer {
 public:
  Lexer(std::shared_ptr<const SourceFile> file, Diagnostics& diags)
      : file_(std::move(file)), s_(file_->text()), diags_(diags) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    for (;;) {
      Token t = next();
      if (t.kind == Tok::kBad) continue;
      out.push_back(t);
      if (t.kind == Tok::kEof) return out;
    }
  }

 private:
  static bool ident_start(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
  }
  static bool ident_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  }

  Span span_from(std::size_t b) const {
    return Span{static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(pos_)};
  }

  void skip_space_and_comments() {
    for (;;) {
      while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
      if (s_.compare(pos_, 2, "/*") != 0) return;
      std::size_t b = pos_;
      int depth = 0;
      while (pos_ < s_.size()) {
        if (s_.compare(pos_, 2, "/*") == 0) {
          ++depth, pos_ += 2;
        } else if (s_.compare(pos_, 2, "*/") == 0) {
          pos_ += 2;
          if (--depth == 0) break;
        } else {
          ++pos_;
        }
      }
      if (depth > 0) diags_.error(file_, span_from(b), "unterminated comment");
    }
  }

  Token next() {
    skip_space_and_comments();
    Token t;
    std::size_t b = pos_;
    if (pos_ >= s_.size()) {
      t.kind = Tok::kEof;
      t.span = span_from(b);
      return t;
    }
    char c = s_[pos_];
    if (c == '-' && s_.compare(pos_, 8, "--BODY--") == 0) {
      pos_ += 8, t.kind = Tok::kBody;
    } else if (c == '-' && s_.compare(pos_, 7, "--END--") == 0) {
      pos_ += 7, t.kind = Tok::kEnd;
    } else if (c == '-' && s_.compare(pos_, 9, "--ABORT--") == 0) {
      pos_ += 9, t.kind = Tok::kAbort;
    } else if (ident_start(c)) {
      // A '.' between digits stays in the word, for the version `v1.1`.
      while (pos_ < s_.size() &&
             (ident_char(s_[pos_]) || (s_[pos_] == '.' && pos_ + 1 < s_.size() &&
                                       std::isdigit(static_cast<unsigned char>(s_[pos_ + 1])) &&
                                       std::isdigit(static_cast<unsigned char>(s_[pos_ - 1])))))
        ++pos_;
      t.text = s_.substr(b, pos_ - b);
      if (pos_ < s_.size() && s_[pos_] == ':') {
        ++pos_;
        t.kind = Tok::kHeader;
      } else {
        t.kind = Tok::kIdent;
      }
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
      t.kind = Tok::kInt;
      t.text = s_.substr(b, pos_ - b);
      t.value = t.text.size() > 9 ? ~std::uint64_t{0} : std::stoull(t.text);
    } else if (c == '"') {
      ++pos_;
      bool closed = false;
      while (pos_ < s_.size()) {
        char d = s_[pos_++];
        if (d == '"') {
          closed = true;
          break;
        }
        if (d == '\\' && pos_ < s_.size()) d = s_[pos_++];
        t.text += d;
      }
      t.kind = Tok::kString;
      if (!closed) diags_.error(file_, span_from(b), "unterminated string");
    } else if (c == '@') {
      ++pos_;
      while (pos_ < s_.size() && ident_char(s_[pos_])) ++pos_;
      t.kind = Tok::kAlias;
      t.text = s_.substr(b + 1, pos_ - b - 1);
    } else if (std::string_view("!&|()[]{}").find(c) != std::string_view::npos) {
      ++pos_;
      t.kind = Tok::kPunct;
      t.text = std::string(1, c);
    } else {
      ++pos_;
      // Skip the rest of a UTF-8 sequence so the caret covers one character.
      while (pos_ < s_.size() && (static_cast<unsigned char>(s_[pos_]) & 0xC0) == 0x80) ++pos_;
      diags_.error(file_, span_from(b),
                   "unexpected character '" + s_.substr(b, pos_ - b) + "' in HOA input");
      t.kind = Tok::kBad;
    }
    t.span = span_from(b);
    return t;
  }

  std::shared_ptr<const SourceFile> file_;
  const std::string& s_;
  Diagnostics& diags_;
  std::size_t pos_ = 0;
};

/// The proposition printed as `name`: an existing bound object
/// (`doctor^{room_b | room_c}`) when one has that canonical name, else the
/// plain proposition `name`.
ltl::Formula proposition_named(const std::string& name) {
  if (name.find("^{") != std::string::npos)
    for (const ltl::Proposition* p : ltl::all_propositions())
      if (p->is_bound_object() && p->name == name)
        return ltl::Formula::object(p->object_class, p->binding);
  return ltl::Formula::ap(name);
}

/// Largest number of states read (keeps a corrupt `States:` from
/// allocating gigabytes).
constexpr std::uint64_t kMaxStates = 1U << 20;

/// Thrown to stop parsing after the first syntax error (reported already).
struct Stop {};

struct RawEdge {
  StateId dst;
  bdd guard;
  bool marked;
};

struct RawState {
  bool defined = false;
  bool marked = false;
  std::string name;
  std::vector<RawEdge> edges;
};

const char* kSupported =
    "vrpc reads Büchi automata: 'Acceptance: 1 Inf(0)' with marks on states or transitions, "
    "or 'Acceptance: 0 t' / '0 f'";

class Parser {
 public:
  Parser(std::shared_ptr<const SourceFile> file, std::vector<Token> toks, Diagnostics& diags)
      : file_(std::move(file)), toks_(std::move(toks)), diags_(diags) {}

  std::optional<Nba> run() {
    try {
      parse_headers();
      parse_body();
    } catch (const Stop&) {
      return std::nullopt;
    }
    if (diags_.has_errors()) return std::nullopt;
    return build();
  }

 private:
  const Token& peek() const { return toks_[pos_]; }
  const Token& take() {
    const Token& t = toks_[pos_];
    if (t.kind != Tok::kEof) ++pos_;
    return t;
  }
  bool is_punct(const char* p) const { return peek().kind == Tok::kPunct && peek().text == p; }

  [[noreturn]] void fail(const Token& at, const std::string& msg) {
    diags_.error(file_, at.span, msg);
    throw Stop{};
  }
  static std::string describe(const Token& t) {
    switch (t.kind) {
      case Tok::kHeader:
        return "header '" + t.text + ":'";
      case Tok::kIdent:
        return "'" + t.text + "'";
      case Tok::kInt:
        return "integer " + t.text;
      case Tok::kString:
        return "string \"" + t.text + "\"";
      case Tok::kAlias:
        return "alias '@" + t.text + "'";
      case Tok::kBody:
        return "'--BODY--'";
      case Tok::kEnd:
        return "'--END--'";
      case Tok::kAbort:
        return "'--ABORT--'";
      case Tok::kPunct:
        return "'" + t.text + "'";
      default:
        return "end of input";
    }
  }
  void expect_punct(const char* p, const char* what) {
    if (!is_punct(p))
      fail(peek(), std::string("expected '") + p + "' " + what + ", found " + describe(peek()));
    take();
  }
  std::uint64_t expect_int(const char* what) {
    if (peek().kind != Tok::kInt)
      fail(peek(), std::string("expected ") + what + ", found " + describe(peek()));
    return take().value;
  }
  StateId expect_state(const char* what) {
    const Token& t = peek();
    std::uint64_t v = expect_int(what);
    if (v >= kMaxStates)
      fail(t, "state number " + t.text + " is too large (vrpc reads at most " +
                  std::to_string(kMaxStates) + " states)");
    if (num_states_ && v >= *num_states_)
      fail(t, "state " + t.text + " is out of range: 'States: " + std::to_string(*num_states_) +
                  "' allows 0 to " + std::to_string(*num_states_ - 1));
    max_state_ = std::max<std::uint64_t>(max_state_, v + 1);
    return static_cast<StateId>(v);
  }
  void reject_conjunction(const char* where) {
    if (is_punct("&"))
      fail(peek(), std::string("alternating automata are not supported (conjunction of states ") +
                       where + "); " + kSupported);
  }
  void skip_to_next_header() {
    while (peek().kind != Tok::kHeader && peek().kind != Tok::kBody && peek().kind != Tok::kEof)
      take();
  }

  // ---- headers
  void parse_headers() {
    if (peek().kind != Tok::kHeader || peek().text != "HOA")
      fail(peek(), "expected 'HOA: v1' at the start of the automaton, found " + describe(peek()));
    take();
    if (peek().kind != Tok::kIdent || (peek().text != "v1" && peek().text != "v1.1"))
      fail(peek(), "unsupported HOA version " + describe(peek()) +
                       "; vrpc reads 'HOA: v1' (and the v1.1 automata that are also v1)");
    take();
    while (peek().kind == Tok::kHeader) {
      const Token h = take();
      if (h.text == "States") {
        const Token& t = peek();
        num_states_ = expect_int("a number of states after 'States:'");
        if (*num_states_ > kMaxStates)
          fail(t, "'States: " + t.text + "' is too many (vrpc reads at most " +
                      std::to_string(kMaxStates) + " states)");
      } else if (h.text == "Start") {
        starts_.push_back(expect_state("a state number after 'Start:'"));
        reject_conjunction("in 'Start:'");
      } else if (h.text == "AP") {
        const Token& nt = peek();
        std::uint64_t n = expect_int("the number of propositions after 'AP:'");
        while (peek().kind == Tok::kString) aps_.push_back(proposition_named(take().text));
        if (aps_.size() != n)
          fail(nt, "'AP: " + nt.text + "' announces " + nt.text + " propositions but " +
                       std::to_string(aps_.size()) + " names follow");
      } else if (h.text == "Alias") {
        if (peek().kind != Tok::kAlias) fail(peek(), "expected '@name' after 'Alias:'");
        std::string a = take().text;
        aliases_[a] = parse_label();
      } else if (h.text == "Acceptance") {
        parse_acceptance();
      } else if (h.text == "State" || h.text == "HOA") {
        fail(h, "header '" + h.text + ":' before '--BODY--'");
      } else {
        skip_to_next_header();  // name:, tool:, acc-name:, properties:, controllable-AP:, ...
      }
    }
    if (peek().kind != Tok::kBody) fail(peek(), "expected '--BODY--', found " + describe(peek()));
    take();
    if (!have_acceptance_) fail(toks_[pos_ - 1], "missing 'Acceptance:' header");
  }

  void parse_acceptance() {
    have_acceptance_ = true;
    std::uint64_t n = expect_int("the number of acceptance sets after 'Acceptance:'");
    std::size_t b = pos_;
    skip_to_next_header();
    if (pos_ == b)
      fail(peek(),
           "expected an acceptance condition after 'Acceptance: " + std::to_string(n) + "'");
    Span sp{toks_[b].span.begin, toks_[pos_ - 1].span.end};
    std::string text = file_->text().substr(sp.begin, sp.end - sp.begin);
    auto tok = [&](std::size_t i) -> const Token& { return toks_[b + i]; };
    std::size_t len = pos_ - b;
    if (len == 1 && tok(0).kind == Tok::kIdent && (tok(0).text == "t" || tok(0).text == "f")) {
      acc_kind_ = tok(0).text == "t" ? Acc::kAll : Acc::kNone;
      return;
    }
    if (len == 4 && tok(0).kind == Tok::kIdent && tok(0).text == "Inf" && tok(1).text == "(" &&
        tok(2).kind == Tok::kInt && tok(3).text == ")" && tok(2).value < n) {
      acc_kind_ = Acc::kBuchi;
      acc_set_ = tok(2).value;
      return;
    }
    std::string what;
    if (text.find("Fin") != std::string::npos && text.find("Inf") != std::string::npos)
      what = " (Rabin, Streett or parity)";
    else if (text.find("Fin") != std::string::npos)
      what = n == 1 ? " (co-Büchi)" : " (generalized co-Büchi)";
    else if (text.find('&') != std::string::npos)
      what = " (generalized Büchi)";
    diags_.error(file_, sp,
                 "unsupported acceptance condition 'Acceptance: " + std::to_string(n) + " " + text +
                     "'" + what + "; " + kSupported);
    throw Stop{};
  }

  // ---- labels: or := and ('|' and)*; and := not ('&' not)*; not := '!' not | atom
  bdd parse_label() {
    bdd r = parse_and();
    while (is_punct("|")) take(), r |= parse_and();
    return r;
  }
  bdd parse_and() {
    bdd r = parse_not();
    while (is_punct("&")) take(), r &= parse_not();
    return r;
  }
  bdd parse_not() {
    struct Depth {
      int& d;
      explicit Depth(int& x) : d(++x) {}
      ~Depth() { --d; }
    } depth(depth_);
    if (depth_ > 1000) fail(peek(), "label nested too deeply (more than 1000 levels)");
    if (is_punct("!")) {
      take();
      return !parse_not();
    }
    const Token& t = peek();
    if (is_punct("(")) {
      take();
      bdd r = parse_label();
      expect_punct(")", "to close the parenthesis");
      return r;
    }
    if (t.kind == Tok::kIdent && (t.text == "t" || t.text == "f")) {
      take();
      return t.text == "t" ? bddtrue : bddfalse;
    }
    if (t.kind == Tok::kInt) {
      take();
      if (t.value >= aps_.size())
        fail(t, "proposition index " + t.text + " is out of range: " +
                    (aps_.empty() ? std::string("no 'AP:' declared")
                                  : "'AP: " + std::to_string(aps_.size()) + "' allows 0 to " +
                                        std::to_string(aps_.size() - 1)));
      return bdd_of_ap(aps_[t.value]);
    }
    if (t.kind == Tok::kAlias) {
      take();
      auto it = aliases_.find(t.text);
      if (it == aliases_.end()) fail(t, "undefined alias '@" + t.text + "'");
      return it->second;
    }
    fail(t, "expected a label ('t', 'f', a proposition index, '!', '(' or an alias), found " +
                describe(t));
  }

  std::vector<std::uint64_t> parse_acc_sig() {
    std::vector<std::uint64_t> sets;
    if (!is_punct("{")) return sets;
    take();
    while (peek().kind == Tok::kInt) sets.push_back(take().value);
    expect_punct("}", "to close the acceptance marks");
    return sets;
  }
  bool has_acc_mark(const std::vector<std::uint64_t>& sets) const {
    return acc_kind_ == Acc::kBuchi && std::find(sets.begin(), sets.end(), acc_set_) != sets.end();
  }

  // ---- body
  void parse_body() {
    while (peek().kind == Tok::kHeader && peek().text == "State") {
      const Token& h = take();
      std::optional<bdd> state_label;
      if (is_punct("[")) {
        take();
        state_label = parse_label();
        expect_punct("]", "to close the state label");
      }
      StateId q = expect_state("a state number after 'State:'");
      if (states_.size() <= q) states_.resize(q + 1);
      RawState& st = states_[q];
      if (st.defined) fail(h, "state " + std::to_string(q) + " is defined twice");
      st.defined = true;
      if (peek().kind == Tok::kString) st.name = take().text;
      st.marked = has_acc_mark(parse_acc_sig());
      while (is_punct("[") || peek().kind == Tok::kInt) {
        const Token& start = peek();
        bdd guard = bddtrue;
        if (is_punct("[")) {
          if (state_label) fail(start, "an edge label on a state that already has a label");
          take();
          guard = parse_label();
          expect_punct("]", "to close the edge label");
        } else if (state_label) {
          guard = *state_label;
        } else {
          fail(start, "implicit edge labels are not supported; label every edge ([0&!1] 2)");
        }
        StateId dst = expect_state("a destination state");
        reject_conjunction("as a destination");
        std::vector<std::uint64_t> m = parse_acc_sig();
        if (!m.empty()) transition_marks_ = true;
        states_[q].edges.push_back(RawEdge{dst, guard, has_acc_mark(m)});
      }
    }
    if (peek().kind != Tok::kEnd)
      fail(peek(), "expected 'State:' or '--END--', found " + describe(peek()));
    take();
  }

  // ---- conversion to a state-based Nba
  Nba build() {
    std::size_t n = num_states_ ? *num_states_ : max_state_;
    n = std::max<std::size_t>({n, states_.size(), max_state_});
    states_.resize(n);
    Nba nba;
    nba.aps = aps_;
    if (n == 0 || starts_.empty()) return nba;  // no initial state: the empty language
    bool any_name = false;
    for (const RawState& s : states_) any_name |= !s.name.empty();
    bool two_copy = acc_kind_ == Acc::kBuchi && transition_marks_;
    auto copy_of = [&](StateId q, bool acc) { return two_copy ? 2 * q + (acc ? 1 : 0) : q; };
    for (StateId q = 0; q < n; ++q)
      for (int c = 0; c < (two_copy ? 2 : 1); ++c) {
        bool acc = acc_kind_ == Acc::kAll ||
                   (acc_kind_ == Acc::kBuchi && (two_copy ? c == 1 : states_[q].marked));
        nba.add_state(acc);
        if (any_name) nba.names.push_back(states_[q].name);
      }
    for (StateId q = 0; q < n; ++q)
      for (const RawEdge& e : states_[q].edges) {
        // A state mark means all outgoing transitions carry it.
        bool marked = e.marked || states_[q].marked;
        for (int c = 0; c < (two_copy ? 2 : 1); ++c)
          nba.add_edge(two_copy ? 2 * q + c : q, copy_of(e.dst, marked), e.guard);
      }
    nba.initial = copy_of(starts_[0], false);
    bool prune = two_copy;
    if (starts_.size() > 1) {
      StateId init = nba.add_state(false);
      if (any_name) nba.names.push_back("init");
      for (StateId s : starts_) {
        std::vector<NbaEdge> es = nba.out[copy_of(s, false)];
        for (const NbaEdge& e : es) nba.add_edge(init, e.dst, e.guard);
      }
      nba.initial = init;
      prune = true;
    }
    return prune ? reachable_part(nba) : nba;
  }

  /// The states reachable from the initial one, renumbered in increasing id order.
  static Nba reachable_part(const Nba& a) {
    std::vector<bool> seen(a.num_states(), false);
    std::deque<StateId> queue{a.initial};
    seen[a.initial] = true;
    while (!queue.empty()) {
      StateId q = queue.front();
      queue.pop_front();
      for (const NbaEdge& e : a.out[q])
        if (!seen[e.dst]) seen[e.dst] = true, queue.push_back(e.dst);
    }
    std::vector<StateId> id(a.num_states(), 0);
    Nba r;
    r.aps = a.aps;
    for (StateId q = 0; q < a.num_states(); ++q)
      if (seen[q]) {
        id[q] = r.add_state(a.accepting[q]);
        if (!a.names.empty()) r.names.push_back(a.names[q]);
      }
    for (StateId q = 0; q < a.num_states(); ++q)
      if (seen[q])
        for (const NbaEdge& e : a.out[q]) r.add_edge(id[q], id[e.dst], e.guard);
    r.initial = id[a.initial];
    return r;
  }

  enum class Acc { kBuchi, kAll, kNone };

  std::shared_ptr<const SourceFile> file_;
  std::vector<Token> toks_;
  Diagnostics& diags_;
  std::size_t pos_ = 0;
  int depth_ = 0;  ///< nesting of labels being parsed
  std::optional<std::uint64_t> num_states_;
  std::uint64_t max_state_ = 0;
  std::vector<StateId> starts_;
  std::vector<ltl::Formula> aps_;
  std::map<std::string, bdd> aliases_;
  bool have_acceptance_ = false;
  Acc acc_kind_ = Acc::kNone;
  std::uint64_t acc_set_ = 0;
  bool transition_marks_ = false;
  std::vector<RawState> states_;
};

}  // namespace

HoaParse parse_hoa(std::shared_ptr<const SourceFile> file) {
  ensure_bdd_init();
  HoaParse r;
  Lexer lexer(file, r.diags);
  std::vector<Token> toks = lexer.run();
  if (r.diags.has_errors()) return r;
  Parser parser(file, std::move(toks), r.diags);
  r.nba = parser.run();
  return r;
}

}  // namespace vrpc::automata
