#include "compiler/automata/bdd_dict.h"

#include <stdexcept>

#include "compiler/common/flat_map.h"
#include "compiler/ltl/print.h"

namespace vrpc::automata {

namespace {

struct Dict {
  FlatMap<int> var_of{64};  // proposition id -> variable
  std::vector<ltl::Formula> ap_of;
};

Dict& dict() {
  static Dict* d = new Dict();
  return *d;
}

void quiet_gbc(int, bddGbcStat*) {}

}  // namespace

void ensure_bdd_init() {
  static bool done = false;
  if (done) return;
  done = true;
  // A small node table to start with (BuDDy grows it when a garbage
  // collection frees too little): the translations' nodes then stay close
  // together in memory; 1 << 18 nodes made first translations slower.
  bdd_init(1 << 14, 1 << 14);
  // The operator caches grow with the node table (one entry per node):
  // with fixed 16K-entry caches the largest bench formula took 74 ms, with
  // growing ones 51 ms (ratio 2: 64 ms, 4: 73 ms); the whole bench then
  // peaks at 18 MB instead of 11 MB.
  bdd_setcacheratio(1);
  bdd_setvarnum(2);
  bdd_gbc_hook(quiet_gbc);
  bdd_setmaxincrease(1 << 22);
}

int bdd_var(ltl::Formula ap) {
  if (!ap || ap.kind() != ltl::Op::kAp) throw std::invalid_argument("bdd_var: not a proposition");
  ensure_bdd_init();
  Dict& d = dict();
  if (const int* v = d.var_of.find(ap.id())) return *v;
  int v = static_cast<int>(d.ap_of.size());
  if (v >= bdd_varnum()) bdd_extvarnum(std::max(8, bdd_varnum()));
  d.ap_of.push_back(ap);
  d.var_of.try_emplace(ap.id(), v);
  return v;
}

int bdd_num_ap_vars() { return static_cast<int>(dict().ap_of.size()); }

ltl::Formula bdd_var_ap(int var) { return dict().ap_of.at(static_cast<std::size_t>(var)); }

bdd bdd_of_ap(ltl::Formula ap) { return bdd_ithvar(bdd_var(ap)); }

bdd bdd_of_boolean(ltl::Formula f) {
  using ltl::Op;
  ensure_bdd_init();
  switch (f.kind()) {
    case Op::kTrue: return bddtrue;
    case Op::kFalse: return bddfalse;
    case Op::kAp: return bdd_of_ap(f);
    case Op::kNot: return !bdd_of_boolean(f[0]);
    case Op::kAnd: {
      bdd r = bddtrue;
      for (std::size_t i = 0; i < f.size(); ++i) r &= bdd_of_boolean(f[i]);
      return r;
    }
    case Op::kOr: {
      bdd r = bddfalse;
      for (std::size_t i = 0; i < f.size(); ++i) r |= bdd_of_boolean(f[i]);
      return r;
    }
    case Op::kXor: return bdd_of_boolean(f[0]) ^ bdd_of_boolean(f[1]);
    case Op::kImplies: return bdd_imp(bdd_of_boolean(f[0]), bdd_of_boolean(f[1]));
    case Op::kEquiv: return bdd_biimp(bdd_of_boolean(f[0]), bdd_of_boolean(f[1]));
    default:
      throw std::invalid_argument("not a Boolean formula: " + ltl::to_string(f));
  }
}

namespace {

using Cube = std::vector<std::pair<int, bool>>;  // (var, positive)

/// Minato–Morreale irredundant sum of products of an interval [lo, hi].
bdd isop(const bdd& lo, const bdd& hi, std::vector<Cube>& cover) {
  if (lo == bddfalse) return bddfalse;
  if (hi == bddtrue) {
    cover.emplace_back();
    return bddtrue;
  }
  int vl = lo == bddtrue ? INT32_MAX : bdd_var2level(bdd_var(lo));
  int vh = hi == bddfalse ? INT32_MAX : bdd_var2level(bdd_var(hi));
  int var = bdd_level2var(std::min(vl, vh));
  bdd x = bdd_ithvar(var), nx = bdd_nithvar(var);
  bdd l0 = bdd_restrict(lo, nx), l1 = bdd_restrict(lo, x);
  bdd h0 = bdd_restrict(hi, nx), h1 = bdd_restrict(hi, x);
  std::vector<Cube> c0, c1, cs;
  bdd r0 = isop(l0 & !h1, h0, c0);
  bdd r1 = isop(l1 & !h0, h1, c1);
  bdd rs = isop((l0 & !r0) | (l1 & !r1), h0 & h1, cs);
  for (Cube& c : c0) c.insert(c.begin(), {var, false}), cover.push_back(std::move(c));
  for (Cube& c : c1) c.insert(c.begin(), {var, true}), cover.push_back(std::move(c));
  for (Cube& c : cs) cover.push_back(std::move(c));
  return (nx & r0) | (x & r1) | rs;
}

}  // namespace

ltl::Formula boolean_of_bdd(const bdd& b) {
  std::vector<Cube> cover;
  isop(b, b, cover);
  std::vector<ltl::Formula> terms;
  for (const Cube& c : cover) {
    std::vector<ltl::Formula> lits;
    for (auto [v, pos] : c) {
      ltl::Formula a = bdd_var_ap(v);
      lits.push_back(pos ? a : ltl::Formula::Not(a));
    }
    terms.push_back(ltl::Formula::And(std::move(lits)));
  }
  return ltl::Formula::Or(std::move(terms));
}

std::string bdd_to_string(const bdd& b) { return ltl::to_string(boolean_of_bdd(b)); }

}  // namespace vrpc::automata
