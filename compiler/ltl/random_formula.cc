#include "compiler/ltl/random_formula.h"

#include <stdexcept>
#include <string>

namespace vrpc::ltl {

namespace {

constexpr Op kLeaves[] = {Op::kAp, Op::kTrue, Op::kFalse};
constexpr Op kUnary[] = {Op::kNot, Op::kX, Op::kF, Op::kG};
constexpr Op kBinary[] = {Op::kAnd, Op::kOr, Op::kXor, Op::kImplies, Op::kEquiv,
                          Op::kU,   Op::kR,  Op::kW,   Op::kM};

bool is_unary(Op op) {
  for (Op u : kUnary)
    if (u == op) return true;
  return false;
}

class Generator {
 public:
  Generator(std::mt19937_64& rng, const RandomFormulaOptions& o) : rng_(rng), o_(o) {
    for (Op op : kLeaves) add(leaves_, op);
    for (Op op : kUnary) add(unary_, op), add(inner_, op);
    for (Op op : kBinary) add(inner_, op);
    if (o_.aps.empty() && o_.weight(Op::kAp) > 0)
      throw std::invalid_argument(
          "random_formula: no propositions given (RandomFormulaOptions::aps)");
    if (leaves_.empty())
      throw std::invalid_argument(
          "random_formula: every leaf (kAp, kTrue, kFalse) has weight 0; give one a weight");
  }

  Formula gen(std::size_t n) {
    if (n <= 1 || (n == 2 && unary_.empty()) || inner_.empty()) return leaf();
    if (n == 2) return Formula::make(pick(unary_), {leaf()});
    Op op = pick(inner_);
    if (is_unary(op)) return Formula::make(op, {gen(n - 1)});
    std::size_t k = uniform_index(rng_, 1, n - 2);
    Formula left = gen(k);
    Formula right = gen(n - 1 - k);
    return Formula::make(op, {left, right});
  }

 private:
  struct Choice {
    Op op;
    unsigned w;
  };
  void add(std::vector<Choice>& v, Op op) {
    if (o_.weight(op) > 0) v.push_back({op, o_.weight(op)});
  }
  Op pick(const std::vector<Choice>& v) {
    unsigned total = 0;
    for (const Choice& c : v) total += c.w;
    std::size_t r = uniform_index(rng_, 0, total - 1);
    for (const Choice& c : v) {
      if (r < c.w) return c.op;
      r -= c.w;
    }
    return v.back().op;
  }
  Formula leaf() {
    switch (pick(leaves_)) {
      case Op::kTrue:
        return Formula::tt();
      case Op::kFalse:
        return Formula::ff();
      default:
        return o_.aps[uniform_index(rng_, 0, o_.aps.size() - 1)];
    }
  }

  std::mt19937_64& rng_;
  const RandomFormulaOptions& o_;
  std::vector<Choice> leaves_, unary_, inner_;
};

}  // namespace

std::array<unsigned, 16> RandomFormulaOptions::default_weights() {
  std::array<unsigned, 16> w{};
  w.fill(1);
  w[static_cast<std::size_t>(Op::kAp)] = 3;
  return w;
}

std::size_t uniform_index(std::mt19937_64& rng, std::size_t lo, std::size_t hi) {
  if (hi <= lo) return lo;
  std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
  // Rejection sampling keeps the draw unbiased.
  std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % span);
  std::uint64_t r;
  do r = rng();
  while (r >= limit);
  return lo + static_cast<std::size_t>(r % span);
}

Formula random_formula(std::mt19937_64& rng, const RandomFormulaOptions& opts) {
  if (opts.min_size < 1 || opts.max_size < opts.min_size)
    throw std::invalid_argument("random_formula: need 1 <= min_size <= max_size, got min_size " +
                                std::to_string(opts.min_size) + ", max_size " +
                                std::to_string(opts.max_size));
  Generator g(rng, opts);
  return g.gen(uniform_index(rng, opts.min_size, opts.max_size));
}

}  // namespace vrpc::ltl
