#include "compiler/ltl/simplify.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "compiler/common/flat_map.h"

namespace vrpc::ltl {

namespace {

using F = Formula;

/// Memo tables, keyed by formula ids (pairs of ids for implications);
/// thread_local so concurrent translations do not race.
struct Memo {
  // Small to start with (they grow with the formulas seen): a process that
  // translates one formula (a vrpc command) would spend more time zeroing
  // and faulting in large tables than translating (1.75 ms instead of
  // 0.55 ms for the hospital task with 2048/4096-entry tables).
  FlatMap<Formula> pos{1 << 9}, neg{1 << 9}, simp{1 << 9};
  FlatMap<bool> imp{1 << 10};
};

/// The SimplifyOptions of the running simplify() call.
thread_local bool t_merge_under_f = true;

/// The memo of the running options; each made on its first use (the one
/// without merge_under_f rarely is: 80 KB, 20 page faults, not to pay for).
Memo& memo() {
  if (t_merge_under_f) {
    thread_local Memo merging;
    return merging;
  }
  thread_local Memo other;
  return other;
}

F nnf_rec(F f, bool negated);

F nnf_rec(F f, bool neg) {
  auto& table = neg ? memo().neg : memo().pos;
  if (const F* r = table.find(f.id())) return *r;
  F r;
  switch (f.kind()) {
    case Op::kTrue:
      r = neg ? F::ff() : F::tt();
      break;
    case Op::kFalse:
      r = neg ? F::tt() : F::ff();
      break;
    case Op::kAp:
      r = neg ? F::Not(f) : f;
      break;
    case Op::kNot:
      r = nnf_rec(f[0], !neg);
      break;
    case Op::kX:
      r = F::X(nnf_rec(f[0], neg));
      break;
    case Op::kF:
      r = neg ? F::G(nnf_rec(f[0], true)) : F::F(nnf_rec(f[0], false));
      break;
    case Op::kG:
      r = neg ? F::F(nnf_rec(f[0], true)) : F::G(nnf_rec(f[0], false));
      break;
    case Op::kAnd:
    case Op::kOr: {
      std::vector<F> kids;
      for (std::size_t i = 0; i < f.size(); ++i) kids.push_back(nnf_rec(f[i], neg));
      r = ((f.kind() == Op::kAnd) != neg) ? F::And(std::move(kids)) : F::Or(std::move(kids));
      break;
    }
    case Op::kXor:
    case Op::kEquiv: {
      // a <-> b = (a & b) | (!a & !b);  !(a <-> b) = a xor b = (a & !b) | (!a & b).
      bool equiv = (f.kind() == Op::kEquiv) != neg;
      F a = nnf_rec(f[0], false), na = nnf_rec(f[0], true);
      F b = nnf_rec(f[1], false), nb = nnf_rec(f[1], true);
      r = equiv ? F::Or(F::And(a, b), F::And(na, nb)) : F::Or(F::And(a, nb), F::And(na, b));
      break;
    }
    case Op::kImplies:
      r = neg ? F::And(nnf_rec(f[0], false), nnf_rec(f[1], true))
              : F::Or(nnf_rec(f[0], true), nnf_rec(f[1], false));
      break;
    case Op::kU:
      r = neg ? F::R(nnf_rec(f[0], true), nnf_rec(f[1], true))
              : F::U(nnf_rec(f[0], false), nnf_rec(f[1], false));
      break;
    case Op::kR:
      r = neg ? F::U(nnf_rec(f[0], true), nnf_rec(f[1], true))
              : F::R(nnf_rec(f[0], false), nnf_rec(f[1], false));
      break;
    case Op::kW:
      r = neg ? F::M(nnf_rec(f[0], true), nnf_rec(f[1], true))
              : F::W(nnf_rec(f[0], false), nnf_rec(f[1], false));
      break;
    case Op::kM:
      r = neg ? F::W(nnf_rec(f[0], true), nnf_rec(f[1], true))
              : F::M(nnf_rec(f[0], false), nnf_rec(f[1], false));
      break;
  }
  table.try_emplace(f.id(), r);
  return r;
}

bool imp(F f, F g);

bool any_kid_implies(F f, F g) {
  for (std::size_t i = 0; i < f.size(); ++i)
    if (imp(f[i], g)) return true;
  return false;
}

bool imp_uncached(F f, F g) {
  // Exact decompositions.
  if (g.kind() == Op::kAnd) {
    for (std::size_t i = 0; i < g.size(); ++i)
      if (!imp(f, g[i])) return false;
    return true;
  }
  if (f.kind() == Op::kOr) {
    for (std::size_t i = 0; i < f.size(); ++i)
      if (!imp(f[i], g)) return false;
    return true;
  }
  if (f.kind() == Op::kAnd && any_kid_implies(f, g)) return true;
  if (g.kind() == Op::kOr) {
    for (std::size_t i = 0; i < g.size(); ++i)
      if (imp(f, g[i])) return true;
  }
  // Rules on the right-hand side.
  switch (g.kind()) {
    case Op::kF:
      if (imp(f, g[0])) return true;
      if (f.kind() == Op::kF && imp(f[0], g[0])) return true;
      if (f.kind() == Op::kX && imp(f[0], g)) return true;
      if (f.kind() == Op::kU && imp(f[1], g)) return true;
      if (f.kind() == Op::kM && imp(f[0], g)) return true;
      break;
    case Op::kG:
      if (f.kind() == Op::kG && imp(f[0], g[0])) return true;
      if (f.is_universal() && imp(f, g[0])) return true;
      break;
    case Op::kX:
      if (f.kind() == Op::kX && imp(f[0], g[0])) return true;
      if (f.is_universal() && imp(f, g[0])) return true;
      break;
    case Op::kU:
      if (imp(f, g[1])) return true;
      if (f.kind() == Op::kU && imp(f[0], g[0]) && imp(f[1], g[1])) return true;
      break;
    case Op::kW:
      if (imp(f, g[1])) return true;
      if ((f.kind() == Op::kU || f.kind() == Op::kW) && imp(f[0], g[0]) && imp(f[1], g[1]))
        return true;
      if (f.is_universal() && imp(f, g[0])) return true;
      break;
    case Op::kR:
      if (imp(f, g[0]) && imp(f, g[1])) return true;
      if (f.is_universal() && imp(f, g[1])) return true;
      if ((f.kind() == Op::kR || f.kind() == Op::kM) && imp(f[0], g[0]) && imp(f[1], g[1]))
        return true;
      break;
    case Op::kM:
      if (imp(f, g[0]) && imp(f, g[1])) return true;
      if (f.kind() == Op::kM && imp(f[0], g[0]) && imp(f[1], g[1])) return true;
      break;
    default:
      break;
  }
  // Rules on the left-hand side.
  switch (f.kind()) {
    case Op::kG:
      return imp(f[0], g);
    case Op::kU:
    case Op::kW:
      return imp(f[0], g) && imp(f[1], g);
    case Op::kR:
    case Op::kM:
      return imp(f[1], g);
    case Op::kF:
      return g.is_eventual() && imp(f[0], g);
    case Op::kX:
      return g.is_eventual() && imp(f[0], g);
    default:
      return false;
  }
}

bool imp(F f, F g) {
  if (f == g || f.is_ff() || g.is_tt()) return true;
  if (f.is_tt() || g.is_ff()) return false;
  if (f.is_literal() && g.is_literal()) return false;
  // Every rule recurses into subformulas, and a proof ends in a subformula
  // common to both sides, a false one on the left or a true one on the
  // right: without a shared proposition or a constant there is none.
  if ((f.ap_mask() & g.ap_mask()) == 0 && !f.has_constant() && !g.has_constant()) return false;
  const std::uint64_t key = (std::uint64_t{f.id()} << 32) | g.id();
  auto& table = memo().imp;
  if (const bool* r = table.find(key)) return *r;
  table.try_emplace(key, false);  // guards against cycles (none expected)
  bool r = imp_uncached(f, g);
  table[key] = r;
  return r;
}

bool suspendable(F f) {
  return f.is_eventual() && f.is_universal();
}

// Constructors that assume simplified operands.
F s_and(std::vector<F> kids);
F s_or(std::vector<F> kids);
F s_F(F x);
F s_G(F x);

F s_X(F x) {
  if (suspendable(x)) return x;
  return F::X(x);
}

F s_F(F x) {
  if (x.is_eventual()) return x;
  switch (x.kind()) {
    case Op::kU:
      return s_F(x[1]);
    case Op::kM:
      return s_F(s_and({x[0], x[1]}));
    case Op::kX:
      return s_X(s_F(x[0]));
    case Op::kOr: {
      // F(a | e) = F a | e for eventual e; suspendable children stay inside
      // (F(G a | G F b) needs fewer states than F G a | G F b).
      std::vector<F> keep, out;
      for (F k : x.kids()) (k.is_eventual() && !suspendable(k) ? out : keep).push_back(k);
      if (out.empty()) break;
      out.push_back(s_F(F::Or(keep)));
      return s_or(std::move(out));
    }
    case Op::kAnd: {
      if (t_merge_under_f) break;
      // F(a & s) = F a & s for suspendable s.
      std::vector<F> keep, out;
      for (F k : x.kids()) (suspendable(k) ? out : keep).push_back(k);
      if (out.empty()) break;
      out.push_back(s_F(F::And(keep)));
      return s_and(std::move(out));
    }
    default:
      break;
  }
  return F::F(x);
}

F s_G(F x) {
  if (x.is_universal()) return x;
  switch (x.kind()) {
    case Op::kR:
      return s_G(x[1]);
    case Op::kW:
      return s_G(s_or({x[0], x[1]}));
    case Op::kX:
      return s_X(s_G(x[0]));
    case Op::kF:
      // G F(a & e) = G F a & G e for eventual e (G F e makes e hold at every
      // position, since e at j implies e at every earlier position).
      if (x[0].kind() == Op::kAnd) {
        std::vector<F> keep, out;
        for (F k : x[0].kids()) (k.is_eventual() ? out : keep).push_back(k);
        if (out.empty()) break;
        for (F& e : out) e = s_G(e);
        out.push_back(s_G(s_F(F::And(keep))));
        return s_and(std::move(out));
      }
      // G F(a | X b) = G F(a | b): G F is insensitive to a shift.
      if (x[0].kind() == Op::kOr) {
        std::vector<F> kids;
        bool any = false;
        for (F k : x[0].kids()) {
          any = any || k.kind() == Op::kX;
          kids.push_back(k.kind() == Op::kX ? k[0] : k);
        }
        if (any) return s_G(s_F(s_or(std::move(kids))));
      }
      break;
    case Op::kAnd: {
      // G(a & u) = G a & u for universal u; G(a & e) = G a & G e for
      // eventual e (kept apart: G e is suspendable).
      std::vector<F> keep, out;
      for (F k : x.kids()) {
        if (k.is_universal())
          out.push_back(k);
        else if (k.is_eventual())
          out.push_back(s_G(k));
        else
          keep.push_back(k);
      }
      if (out.empty()) break;
      out.push_back(s_G(F::And(keep)));
      return s_and(std::move(out));
    }
    case Op::kOr: {
      std::vector<F> keep, out;
      for (F k : x.kids()) (suspendable(k) ? out : keep).push_back(k);
      if (out.empty()) break;
      out.push_back(s_G(F::Or(keep)));
      return s_or(std::move(out));
    }
    default:
      break;
  }
  return F::G(x);
}

F s_W(F a, F b);

/// For `b` = `c | G a | ...`: the disjunction without `G a`, else null.
F without_G(F b, F a) {
  if (b.kind() != Op::kOr) return F();
  std::vector<F> rest;
  bool found = false;
  for (F k : b.kids()) {
    if (!found && k.kind() == Op::kG && k[0] == a)
      found = true;
    else
      rest.push_back(k);
  }
  return found ? F::Or(rest) : F();
}

F s_U(F a, F b) {
  if (b.is_eventual() || imp(a, b)) return b;
  if (F rest = without_G(b, a)) return s_W(a, rest);  // a U (b | G a) = a W b
  if (a.is_tt()) return s_F(b);
  if (b.kind() == Op::kU && b[0] == a) return b;
  // a U b = F b when F b implies a (a then holds wherever b is still ahead);
  // only tried for eventual a, where the implication can hold.
  if (a.is_eventual())
    if (F fb = s_F(b); imp(fb, a)) return fb;
  if (a.kind() == Op::kX && b.kind() == Op::kX) return s_X(F::U(a[0], b[0]));
  return F::U(a, b);
}

F s_R(F a, F b) {
  if (b.is_universal() || imp(b, a)) return b;
  if (a.is_ff()) return s_G(b);
  if (b.kind() == Op::kR && b[0] == a) return b;
  // a R b = G b when a implies G b (the dual of a U b = F b).
  if (a.is_universal())
    if (F gb = s_G(b); imp(a, gb)) return gb;
  if (a.kind() == Op::kX && b.kind() == Op::kX) return s_X(F::R(a[0], b[0]));
  return F::R(a, b);
}

F s_W(F a, F b) {
  if (imp(a, b)) return b;
  if (F rest = without_G(b, a)) return s_W(a, rest);  // a W (b | G a) = a W b
  if (b.is_ff()) return s_G(a);
  if (a.is_universal()) return s_or({a, b});
  // a W e = e | G a for eventual e (a U e = e).
  if (b.is_eventual()) return s_or({b, s_G(a)});
  if (b.kind() == Op::kW && b[0] == a) return b;
  if (a.kind() == Op::kX && b.kind() == Op::kX) return s_X(F::W(a[0], b[0]));
  return F::W(a, b);
}

F s_M(F a, F b) {
  if (imp(b, a)) return b;
  if (b.is_tt()) return s_F(a);
  // a M u = u & F a for universal u (the dual of a W e = e | G a).
  if (b.is_universal()) return s_and({b, s_F(a)});
  if (b.kind() == Op::kM && b[0] == a) return b;
  if (a.kind() == Op::kX && b.kind() == Op::kX) return s_X(F::M(a[0], b[0]));
  return F::M(a, b);
}

/// Drops children made redundant by another child: for `&`, a child implied
/// by a sibling; for `|`, a child implying a sibling. Returns the absorbing
/// constant when a child contradicts (resp. complements) a sibling.
F prune(Op op, F built) {
  if (built.kind() != op) return built;
  std::vector<F> kids = built.children();
  const bool is_and = op == Op::kAnd;
  std::vector<bool> dead(kids.size(), false);
  for (std::size_t i = 0; i < kids.size(); ++i) {
    for (std::size_t j = 0; j < kids.size(); ++j) {
      if (i == j || dead[j]) continue;
      if (is_and ? imp(kids[j], kids[i]) : imp(kids[i], kids[j])) {
        dead[i] = true;
        break;
      }
    }
  }
  std::vector<F> out;
  for (std::size_t i = 0; i < kids.size(); ++i)
    if (!dead[i]) out.push_back(kids[i]);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t j = i + 1; j < out.size(); ++j) {
      // imp() needs a shared proposition or a constant (the negation has
      // the same ones): skip building the negation otherwise.
      if ((out[i].ap_mask() & out[j].ap_mask()) == 0 && !out[i].has_constant() &&
          !out[j].has_constant())
        continue;
      if (is_and && imp(out[i], negate_nnf(out[j]))) return F::ff();
      if (!is_and && imp(negate_nnf(out[i]), out[j])) return F::tt();
    }
  return is_and ? F::And(std::move(out)) : F::Or(std::move(out));
}

F simp_rec(F f);

/// Pairs a binary temporal child with a unary sibling: for `|`,
/// `(a U b) | G a` = `a W b`; for `&`, `(a R b) & F a` = `a M b` and
/// `(a W b) & F b` = `a U b`. Returns `built` unchanged when nothing pairs.
F pair_up(Op op, F built) {
  if (built.kind() != op) return built;
  std::vector<F> kids = built.children();
  auto find = [&](F g) { return std::find(kids.begin(), kids.end(), g); };
  bool changed = false;
  for (std::size_t i = 0; i < kids.size(); ++i) {
    F k = kids[i];
    F partner, repl;
    if ((op == Op::kOr && k.kind() == Op::kU && k[1].kind() == Op::kAnd) ||
        (op == Op::kAnd && k.kind() == Op::kR && k[1].kind() == Op::kOr)) {
      // (a U (b & e)) | !(a U b) = (a & !b) W ((!a & !b) | (b & e)) for
      // eventual e: at the first position where !a | b holds, b & e holds
      // there or never later (e at j holds at every earlier position), and
      // !a & !b makes a U b false. Dually (negated), (a R (b | u)) & !(a R b)
      // for universal u.
      const bool is_or = op == Op::kOr;
      std::vector<F> plain, ev;
      for (F c : k[1].kids())
        ((is_or ? c.is_eventual() : c.is_universal()) ? ev : plain).push_back(c);
      if (!plain.empty() && !ev.empty()) {
        F a = is_or ? k[0] : negate_nnf(k[0]), na = is_or ? negate_nnf(k[0]) : k[0];
        F b0 = is_or ? F::And(plain) : F::Or(plain);
        F b = is_or ? b0 : negate_nnf(b0), nb = is_or ? negate_nnf(b0) : b0;
        F e = is_or ? F::And(ev) : negate_nnf(F::Or(ev));
        auto it = find(is_or ? F::R(na, nb) : F::U(a, b));
        if (it != kids.end()) {
          F w = F::W(F::And(a, nb), F::Or(F::And(na, nb), F::And(b, e)));
          kids[i] = simp_rec(is_or ? w : negate_nnf(w));
          kids.erase(it);
          changed = true;
          i = static_cast<std::size_t>(-1);  // restart: indices moved
          continue;
        }
      }
    }
    if (op == Op::kOr && k.kind() == Op::kU) {
      partner = F::G(k[0]);
      repl = F::W(k[0], k[1]);
    } else if (op == Op::kOr && k.kind() == Op::kF && k[0].kind() == Op::kAnd) {
      // F(a & e) | G !a = !a W (a & e) for Boolean a and eventual e (the
      // first a-position already has e, since e at j holds before j).
      std::vector<F> boolean;
      bool ok = true;
      for (F c : k[0].kids()) {
        if (c.is_boolean())
          boolean.push_back(c);
        else
          ok = ok && c.is_eventual();
      }
      if (!ok || boolean.empty()) continue;
      F na = negate_nnf(F::And(boolean));
      partner = F::G(na);
      repl = F::W(na, k[0]);
    } else if (op == Op::kAnd && k.kind() == Op::kR) {
      partner = F::F(k[0]);
      repl = F::M(k[0], k[1]);
    } else if (op == Op::kAnd && k.kind() == Op::kW) {
      partner = F::F(k[1]);
      repl = F::U(k[0], k[1]);
    } else {
      continue;
    }
    auto it = find(partner);
    if (it == kids.end()) continue;
    kids[i] = repl;
    kids.erase(it);
    changed = true;
    i = static_cast<std::size_t>(-1);  // restart: indices moved
  }
  if (!changed) return built;
  return op == Op::kAnd ? s_and(std::move(kids)) : s_or(std::move(kids));
}

/// In `A & (B & x | C)` with a sibling of the disjunction implying x,
/// drops x: the result `A & (B | C)` is equivalent.
F contextual_and(F built) {
  if (built.kind() != Op::kAnd) return built;
  std::vector<F> kids = built.children();
  bool changed = false;
  for (std::size_t i = 0; i < kids.size(); ++i) {
    if (kids[i].kind() != Op::kOr) continue;
    std::vector<F> disjuncts;
    bool touched = false;
    for (F d : kids[i].kids()) {
      if (d.kind() != Op::kAnd) {
        disjuncts.push_back(d);
        continue;
      }
      std::vector<F> keep;
      for (F x : d.kids()) {
        bool implied = false;
        for (std::size_t j = 0; j < kids.size() && !implied; ++j)
          implied = j != i && imp(kids[j], x);
        if (implied)
          touched = true;
        else
          keep.push_back(x);
      }
      disjuncts.push_back(s_and(std::move(keep)));
    }
    if (touched) {
      kids[i] = s_or(std::move(disjuncts));
      changed = true;
    }
  }
  return changed ? s_and(std::move(kids)) : built;
}

F s_and_raw(std::vector<F> kids);

F s_and(std::vector<F> kids) {
  return contextual_and(s_and_raw(std::move(kids)));
}

F s_and_raw(std::vector<F> kids) {
  F built = F::And(std::move(kids));
  if (built.kind() != Op::kAnd) return built;
  std::vector<F> rest, gs, xs, fgs;
  for (F k : built.kids()) {
    if (k.kind() == Op::kF && k[0].kind() == Op::kG)
      fgs.push_back(k[0][0]);
    else if (k.kind() == Op::kG && !k[0].is_eventual())
      gs.push_back(k[0]);
    else if (k.kind() == Op::kX)
      xs.push_back(k[0]);
    else
      rest.push_back(k);
  }
  bool changed = false;
  auto merge = [&](std::vector<F>& group, auto wrap) {
    if (group.size() >= 2) {
      changed = true;
      rest.push_back(wrap(s_and(group)));
    } else {
      for (F g : group) rest.push_back(wrap(g));
    }
  };
  merge(gs, [](F x) { return F::G(x); });
  merge(xs, [](F x) { return F::X(x); });
  merge(fgs, [](F x) { return F::F(F::G(x)); });
  {
    // F a & s = F(a & s) for suspendable s, when there is one F child (so
    // that a disjunction of such conjunctions merges under one F).
    std::size_t nf = 0, ns = 0;
    for (F k : rest) {
      if (k.kind() == Op::kF && !suspendable(k))
        ++nf;
      else if (suspendable(k))
        ++ns;
    }
    if (nf == 1 && ns >= 1 && t_merge_under_f) {
      std::vector<F> inside, others;
      for (F k : rest) {
        if (k.kind() == Op::kF && !suspendable(k))
          inside.push_back(k[0]);
        else if (suspendable(k))
          inside.push_back(k);
        else
          others.push_back(k);
      }
      others.push_back(F::F(F::And(inside)));
      rest = std::move(others);
      changed = true;
    }
  }
  if (changed) {
    // Rebuild the merged children through the simplifying constructors.
    for (F& k : rest) {
      if (k.kind() == Op::kG)
        k = s_G(k[0]);
      else if (k.kind() == Op::kX)
        k = s_X(k[0]);
      else if (k.kind() == Op::kF)
        k = s_F(k[0]);
    }
    built = F::And(rest);
    if (built.kind() != Op::kAnd) return built;
  }
  built = pair_up(Op::kAnd, built);
  return prune(Op::kAnd, built);
}

F s_or(std::vector<F> kids) {
  F built = F::Or(std::move(kids));
  if (built.kind() != Op::kOr) return built;
  std::vector<F> rest, fs, xs, gfs;
  for (F k : built.kids()) {
    if (k.kind() == Op::kG && k[0].kind() == Op::kF)
      gfs.push_back(k[0][0]);
    else if (k.kind() == Op::kF)
      fs.push_back(k[0]);
    else if (k.kind() == Op::kX)
      xs.push_back(k[0]);
    else
      rest.push_back(k);
  }
  bool changed = false;
  auto merge = [&](std::vector<F>& group, auto wrap) {
    if (group.size() >= 2) {
      changed = true;
      rest.push_back(wrap(s_or(group)));
    } else {
      for (F g : group) rest.push_back(wrap(g));
    }
  };
  merge(xs, [](F x) { return F::X(x); });
  merge(gfs, [](F x) { return F::G(F::F(x)); });
  bool fs_suspendable = true;
  for (F x : fs) fs_suspendable = fs_suspendable && x.is_universal();
  if (fs_suspendable && !xs.empty()) {
    // X a | s = X(a | s) for suspendable s (s = X s), F s being
    // suspendable too when s is universal.
    std::vector<F> others, inside;
    for (F x : fs) inside.push_back(F::F(x));
    bool has_x = false;
    for (F k : rest) {
      if (k.kind() == Op::kX && !has_x) {
        inside.push_back(k[0]);
        has_x = true;
      } else if (suspendable(k)) {
        inside.push_back(k);
      } else {
        others.push_back(k);
      }
    }
    // Only when the disjunction inside merges into one formula: else the
    // X adds a state that splits into the same successors.
    F merged = has_x && inside.size() >= 2 ? s_or(inside) : F::ff();
    if (has_x && inside.size() >= 2 && merged.kind() != Op::kOr) {
      others.push_back(F::X(merged));
      rest = std::move(others);
      fs.clear();
      changed = true;
    }
  }
  {
    // F a | s = F(a | s) for suspendable s (s = F s), and a suspendable
    // conjunction with one F child, F b & s', counts as F(b & s'): the
    // disjunction then needs one postponing state instead of one per child.
    std::vector<F> others, fable;
    bool real = !fs.empty() && t_merge_under_f;
    for (F k : rest) {
      if (!suspendable(k)) {
        others.push_back(k);
        continue;
      }
      F x = k;
      if (k.kind() == Op::kAnd) {
        std::size_t nf = 0;
        for (F c : k.kids()) nf += c.kind() == Op::kF;
        if (nf == 1) {
          std::vector<F> inside;
          for (F c : k.kids()) inside.push_back(c.kind() == Op::kF ? c[0] : c);
          x = F::And(inside);
          real = true;
        }
      } else if (k.kind() == Op::kF) {
        x = k[0];
        real = true;
      }
      fable.push_back(x);
    }
    if (real && fs.size() + fable.size() >= 2 && !fable.empty()) {
      for (F x : fable) fs.push_back(x);
      rest = std::move(others);
      changed = true;
    }
  }
  merge(fs, [](F x) { return F::F(x); });
  if (changed) {
    for (F& k : rest) {
      if (k.kind() == Op::kG)
        k = s_G(k[0]);
      else if (k.kind() == Op::kX)
        k = s_X(k[0]);
      else if (k.kind() == Op::kF)
        k = s_F(k[0]);
    }
    built = F::Or(rest);
    if (built.kind() != Op::kOr) return built;
  }
  built = pair_up(Op::kOr, built);
  return prune(Op::kOr, built);
}

F simp_rec(F f) {
  auto& table = memo().simp;
  if (const F* r = table.find(f.id())) return *r;
  F r;
  switch (f.kind()) {
    case Op::kTrue:
    case Op::kFalse:
    case Op::kAp:
      r = f;
      break;
    case Op::kNot:
      r = f;
      break;  // NNF: only literals are negated
    case Op::kX:
      r = s_X(simp_rec(f[0]));
      break;
    case Op::kF:
      r = s_F(simp_rec(f[0]));
      break;
    case Op::kG:
      r = s_G(simp_rec(f[0]));
      break;
    case Op::kAnd:
    case Op::kOr: {
      std::vector<F> kids;
      for (F k : f.kids()) kids.push_back(simp_rec(k));
      r = f.kind() == Op::kAnd ? s_and(std::move(kids)) : s_or(std::move(kids));
      break;
    }
    case Op::kU:
      r = s_U(simp_rec(f[0]), simp_rec(f[1]));
      break;
    case Op::kR:
      r = s_R(simp_rec(f[0]), simp_rec(f[1]));
      break;
    case Op::kW:
      r = s_W(simp_rec(f[0]), simp_rec(f[1]));
      break;
    case Op::kM:
      r = s_M(simp_rec(f[0]), simp_rec(f[1]));
      break;
    default:
      r = f;
      break;  // not reached on NNF input
  }
  table.try_emplace(f.id(), r);
  return r;
}

}  // namespace

Formula nnf(Formula f) {
  return nnf_rec(f, false);
}
Formula negate_nnf(Formula f) {
  return nnf_rec(f, true);
}
bool syntactic_implies(Formula f, Formula g) {
  return imp(f, g);
}

Formula simplify(Formula f, const SimplifyOptions& opts) {
  struct Mode {
    bool saved = t_merge_under_f;
    ~Mode() { t_merge_under_f = saved; }
  } mode;
  t_merge_under_f = opts.merge_under_f;
  Formula r = simp_rec(nnf(f));
  // A second pass catches rewrites enabled by the first one.
  Formula r2 = simp_rec(r);
  return r2;
}

}  // namespace vrpc::ltl
