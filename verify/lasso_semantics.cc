#include "verify/lasso_semantics.h"

#include <cassert>
#include <stdexcept>
#include <unordered_map>

namespace vrpc::verify {

namespace {

using ltl::Formula;
using ltl::Op;
using Truth = std::vector<bool>;

class Evaluator {
 public:
  explicit Evaluator(const automata::LassoWord& w)
      : w_(w), p_(w.prefix.size()), n_(w.prefix.size() + w.cycle.size()) {
    if (w.cycle.empty()) throw std::invalid_argument("holds: the lasso word has an empty cycle");
    if (w.aps.size() > 64)
      throw std::invalid_argument("holds: a word has at most 64 propositions, got " +
                                  std::to_string(w.aps.size()));
  }

  const Truth& eval(Formula f) {
    auto it = memo_.find(f);
    if (it != memo_.end()) return it->second;
    Truth t = compute(f);
    return memo_.emplace(f, std::move(t)).first->second;
  }

 private:
  std::size_t succ(std::size_t i) const { return i + 1 < n_ ? i + 1 : p_; }

  Truth compute(Formula f) {
    Truth r(n_, false);
    switch (f.kind()) {
      case Op::kFalse:
        return r;
      case Op::kTrue:
        return Truth(n_, true);
      case Op::kAp: {
        int bit = -1;
        for (std::size_t k = 0; k < w_.aps.size(); ++k)
          if (w_.aps[k] == f) bit = static_cast<int>(k);
        if (bit < 0) return r;  // absent from the word: false
        for (std::size_t i = 0; i < n_; ++i) r[i] = (w_.at(i) >> bit) & 1U;
        return r;
      }
      case Op::kNot: {
        const Truth& a = eval(f[0]);
        for (std::size_t i = 0; i < n_; ++i) r[i] = !a[i];
        return r;
      }
      case Op::kX: {
        const Truth& a = eval(f[0]);
        for (std::size_t i = 0; i < n_; ++i) r[i] = a[succ(i)];
        return r;
      }
      case Op::kAnd:
      case Op::kOr: {
        bool is_and = f.kind() == Op::kAnd;
        r.assign(n_, is_and);
        for (std::size_t c = 0; c < f.size(); ++c) {
          const Truth& a = eval(f[c]);
          for (std::size_t i = 0; i < n_; ++i) r[i] = is_and ? (r[i] && a[i]) : (r[i] || a[i]);
        }
        return r;
      }
      case Op::kXor:
      case Op::kImplies:
      case Op::kEquiv: {
        Truth a = eval(f[0]);  // copy: eval(f[1]) may rehash the memo
        const Truth& b = eval(f[1]);
        for (std::size_t i = 0; i < n_; ++i) {
          if (f.kind() == Op::kXor)
            r[i] = a[i] != b[i];
          else if (f.kind() == Op::kImplies)
            r[i] = !a[i] || b[i];
          else
            r[i] = a[i] == b[i];
        }
        return r;
      }
      case Op::kF:
        return fixpoint(Truth(n_, true), eval(f[0]), /*until=*/true, /*least=*/true);
      case Op::kG:
        return fixpoint(Truth(n_, false), eval(f[0]), false, false);
      case Op::kU: {
        Truth a = eval(f[0]);
        return fixpoint(a, eval(f[1]), true, true);
      }
      case Op::kW: {
        Truth a = eval(f[0]);
        return fixpoint(a, eval(f[1]), true, false);
      }
      case Op::kR: {
        Truth a = eval(f[0]);
        return fixpoint(a, eval(f[1]), false, false);
      }
      case Op::kM: {
        Truth a = eval(f[0]);
        return fixpoint(a, eval(f[1]), false, true);
      }
    }
    assert(false && "unknown operator");
    return r;
  }

  /// Until-like: r = b | (a & X r); release-like: r = b & (a | X r).
  /// `least` picks the least fixpoint (U, M, F) or the greatest (W, R, G).
  Truth fixpoint(const Truth& a, const Truth& b, bool until, bool least) const {
    Truth r(n_, !least);
    auto step = [&](std::size_t i) {
      bool next = r[succ(i)];
      r[i] = until ? (b[i] || (a[i] && next)) : (b[i] && (a[i] || next));
    };
    // Two backward sweeps over the cycle: after the first, the value at the
    // first cycle position p is exact (its future does not wrap before
    // reaching p again), so the second sweep is exact everywhere.
    for (int sweep = 0; sweep < 2; ++sweep)
      for (std::size_t i = n_; i-- > p_;) step(i);
    for (std::size_t i = p_; i-- > 0;) step(i);
    return r;
  }

  const automata::LassoWord& w_;
  std::size_t p_, n_;
  std::unordered_map<Formula, Truth> memo_;
};

}  // namespace

std::vector<bool> holds_at(ltl::Formula f, const automata::LassoWord& w) {
  Evaluator e(w);
  return e.eval(f);
}

bool holds(ltl::Formula f, const automata::LassoWord& w) {
  return holds_at(f, w)[0];
}

}  // namespace vrpc::verify
