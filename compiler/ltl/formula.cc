#include "compiler/ltl/formula.h"

#include "compiler/ltl/print.h"

#include <algorithm>
#include <cassert>
#include <deque>
#include <mutex>
#include <span>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "compiler/common/flat_map.h"

namespace vrpc::ltl {

namespace {

struct Key {
  Op op;
  const std::vector<const Node*>* kids;
  const Proposition* prop;
};

std::size_t hash_of(Op op, std::span<const Node* const> kids, const Proposition* prop) {
  std::size_t h = std::hash<int>()(static_cast<int>(op)) * 0x9E3779B97F4A7C15ull;
  h ^= std::hash<const void*>()(prop) + 0x9E3779B9 + (h << 6) + (h >> 2);
  for (const Node* k : kids) h ^= std::hash<const void*>()(k) + 0x9E3779B9 + (h << 6) + (h >> 2);
  return h;
}

bool same_node(const Node* a, std::size_t hash, Op op, std::span<const Node* const> kids,
               const Proposition* prop) {
  return a->hash == hash && a->op == op && a->prop == prop &&
         std::equal(a->kids.begin(), a->kids.end(), kids.begin(), kids.end());
}

}  // namespace

/// The unique table. Guarded by a mutex so that formulas may be built from
/// several threads; nodes are never freed.
struct Factory {
  std::mutex mu;
  std::deque<Node> nodes;
  // The interned nodes by hash (colliding hashes probe on, see
  // next_probe_key); small at start-up, which every vrpc process pays.
  FlatMap<const Node*> table{1 << 12};
  std::deque<Proposition> props;
  // (class, binding node) -> proposition; binding null for plain names.
  std::unordered_map<std::string, std::vector<Proposition*>> by_name;

  static Factory& get() {
    static Factory* f = new Factory();  // intentionally leaked: formulas outlive statics
    return *f;
  }

  /// The node (op, kids, prop), created when new (the kids are copied only
  /// then: most calls find an existing node).
  Formula intern(Op op, std::span<const Node* const> kids, const Proposition* prop) {
    const std::size_t hash = hash_of(op, kids, prop);
    std::lock_guard<std::mutex> lock(mu);
    std::uint64_t key = hash == FlatMap<const Node*>::kEmpty ? 0 : hash;
    for (const Node** found; (found = table.find(key)); key = next_probe_key(key))
      if (same_node(*found, hash, op, kids, prop)) return Formula(*found);
    nodes.push_back(Node{op, static_cast<std::uint32_t>(nodes.size()), hash,
                         std::vector<const Node*>(kids.begin(), kids.end()), prop});
    Node* n = &nodes.back();
    classify(*n);
    table.try_emplace(key, n);
    return Formula(n);
  }

  const Proposition* proposition(std::string_view cls, Formula binding, std::string name) {
    std::lock_guard<std::mutex> lock(mu);
    auto& bucket = by_name[name];
    for (Proposition* p : bucket)
      if (p->binding == binding && p->object_class == cls) return p;
    props.push_back({std::move(name), std::string(cls), binding,
                     static_cast<std::uint32_t>(props.size()), {}});
    props.back().spot_text = ap_to_string(props.back(), Syntax::kSpot);
    bucket.push_back(&props.back());
    return &props.back();
  }

  static void classify(Node& n) {
    auto all = [&](auto pred) {
      return std::all_of(n.kids.begin(), n.kids.end(), pred);
    };
    std::uint64_t len = 1;
    for (const Node* k : n.kids) {
      len += k->length;
      n.ap_mask |= k->ap_mask;
      n.has_constant = n.has_constant || k->has_constant;
    }
    if (n.op == Op::kAp) n.ap_mask |= std::uint64_t{1} << (n.prop->index % 64);
    if (n.op == Op::kTrue || n.op == Op::kFalse) n.has_constant = true;
    n.length = static_cast<std::uint32_t>(std::min<std::uint64_t>(len, UINT32_MAX));
    const Node* a = n.kids.empty() ? nullptr : n.kids[0];
    const Node* b = n.kids.size() > 1 ? n.kids[1] : nullptr;
    switch (n.op) {
      case Op::kFalse:
      case Op::kTrue:
        n.boolean = n.nnf = n.eventual = n.universal = true;
        n.safety = n.guarantee = n.obligation = true;
        break;
      case Op::kAp:
        n.boolean = n.nnf = n.safety = n.guarantee = n.obligation = true;
        break;
      case Op::kNot:
        n.boolean = a->boolean;
        n.nnf = a->op == Op::kAp;
        n.eventual = a->universal;
        n.universal = a->eventual;
        n.safety = a->guarantee;
        n.guarantee = a->safety;
        n.obligation = a->obligation;
        break;
      case Op::kX:
        n.nnf = a->nnf;
        n.eventual = a->eventual;
        n.universal = a->universal;
        n.safety = a->safety;
        n.guarantee = a->guarantee;
        n.obligation = a->obligation;
        break;
      case Op::kF:
        n.nnf = a->nnf;
        n.eventual = true;
        n.universal = a->universal;
        n.guarantee = a->guarantee;
        n.safety = false;
        n.obligation = a->guarantee;
        break;
      case Op::kG:
        n.nnf = a->nnf;
        n.universal = true;
        n.eventual = a->eventual;
        n.safety = a->safety;
        n.obligation = a->safety;
        break;
      case Op::kAnd:
      case Op::kOr:
        n.boolean = all([](const Node* k) { return k->boolean; });
        n.nnf = all([](const Node* k) { return k->nnf; });
        n.eventual = all([](const Node* k) { return k->eventual; });
        n.universal = all([](const Node* k) { return k->universal; });
        n.safety = all([](const Node* k) { return k->safety; });
        n.guarantee = all([](const Node* k) { return k->guarantee; });
        n.obligation = all([](const Node* k) { return k->obligation; });
        break;
      case Op::kXor:
      case Op::kEquiv: {
        bool both = a->safety && a->guarantee && b->safety && b->guarantee;
        n.boolean = a->boolean && b->boolean;
        n.safety = n.guarantee = both;
        n.obligation = a->obligation && b->obligation;
        break;
      }
      case Op::kImplies:
        n.boolean = a->boolean && b->boolean;
        n.eventual = a->universal && b->eventual;
        n.universal = a->eventual && b->universal;
        n.safety = a->guarantee && b->safety;
        n.guarantee = a->safety && b->guarantee;
        n.obligation = a->obligation && b->obligation;
        break;
      case Op::kU:
        n.nnf = a->nnf && b->nnf;
        n.eventual = b->eventual;  // a U e = e; (F p) U q is not eventual
        n.universal = a->universal && b->universal;
        n.guarantee = a->guarantee && b->guarantee;
        n.obligation = n.guarantee;
        break;
      case Op::kM:
        n.nnf = a->nnf && b->nnf;
        n.eventual = b->eventual;
        n.universal = a->universal && b->universal;
        n.guarantee = a->guarantee && b->guarantee;
        n.obligation = n.guarantee;
        break;
      case Op::kR:
        n.nnf = a->nnf && b->nnf;
        n.universal = b->universal;  // a R u = u; (G p) R q is not universal
        n.eventual = a->eventual && b->eventual;
        n.safety = a->safety && b->safety;
        n.obligation = n.safety;
        break;
      case Op::kW:
        n.nnf = a->nnf && b->nnf;
        n.universal = b->universal;
        n.eventual = a->eventual && b->eventual;
        n.safety = a->safety && b->safety;
        n.obligation = n.safety;
        break;
    }
    if (n.boolean) n.safety = n.guarantee = n.obligation = true;
  }
};

namespace {

Formula leaf(Op op) { return Factory::get().intern(op, {}, nullptr); }

/// Canonical name of a bound object: `cls^{binding}` with the binding
/// printed in Spot syntax (Boolean formulas only).
std::string bound_name(std::string_view cls, Formula b) {
  return std::string(cls) + "^{" + binding_to_string(b) + "}";
}

}  // namespace

const char* op_name(Op op) {
  switch (op) {
    case Op::kFalse: return "false";
    case Op::kTrue: return "true";
    case Op::kAp: return "ap";
    case Op::kNot: return "!";
    case Op::kX: return "X";
    case Op::kF: return "F";
    case Op::kG: return "G";
    case Op::kAnd: return "&";
    case Op::kOr: return "|";
    case Op::kXor: return "xor";
    case Op::kImplies: return "->";
    case Op::kEquiv: return "<->";
    case Op::kU: return "U";
    case Op::kR: return "R";
    case Op::kW: return "W";
    case Op::kM: return "M";
  }
  return "?";
}

Formula Formula::tt() { return leaf(Op::kTrue); }
Formula Formula::ff() { return leaf(Op::kFalse); }

Formula Formula::ap(std::string_view name) {
  const Proposition* p = Factory::get().proposition("", Formula(), std::string(name));
  return Factory::get().intern(Op::kAp, {}, p);
}

Formula Formula::object(std::string_view cls, Formula binding) {
  if (!binding || binding.is_tt()) return ap(cls);
  if (!binding.is_boolean())
    throw std::invalid_argument("binding of '" + std::string(cls) + "' must be Boolean");
  const Proposition* p = Factory::get().proposition(cls, binding, bound_name(cls, binding));
  return Factory::get().intern(Op::kAp, {}, p);
}

Formula Formula::Not(Formula f) {
  switch (f.kind()) {
    case Op::kTrue: return ff();
    case Op::kFalse: return tt();
    case Op::kNot: return f[0];
    default: const Node* kids[] = {f.node_};
  return Factory::get().intern(Op::kNot, kids, nullptr);
  }
}

Formula Formula::X(Formula f) {
  if (f.is_constant()) return f;
  const Node* kids[] = {f.node_};
  return Factory::get().intern(Op::kX, kids, nullptr);
}

Formula Formula::F(Formula f) {
  if (f.is_constant() || f.kind() == Op::kF) return f;
  const Node* kids[] = {f.node_};
  return Factory::get().intern(Op::kF, kids, nullptr);
}

Formula Formula::G(Formula f) {
  if (f.is_constant() || f.kind() == Op::kG) return f;
  const Node* kids[] = {f.node_};
  return Factory::get().intern(Op::kG, kids, nullptr);
}

Formula Formula::And(std::vector<Formula> fs) { return make(Op::kAnd, std::move(fs)); }
Formula Formula::Or(std::vector<Formula> fs) { return make(Op::kOr, std::move(fs)); }

Formula Formula::Xor(Formula a, Formula b) {
  if (a == b) return ff();
  if (a.is_ff()) return b;
  if (b.is_ff()) return a;
  if (a.is_tt()) return Not(b);
  if (b.is_tt()) return Not(a);
  if (Not(a) == b) return tt();
  if (b < a) std::swap(a, b);
  const Node* kids[] = {a.node_, b.node_};
  return Factory::get().intern(Op::kXor, kids, nullptr);
}

Formula Formula::Implies(Formula a, Formula b) {
  if (a.is_tt()) return b;
  if (a.is_ff() || b.is_tt() || a == b) return tt();
  if (b.is_ff()) return Not(a);
  const Node* kids[] = {a.node_, b.node_};
  return Factory::get().intern(Op::kImplies, kids, nullptr);
}

Formula Formula::Equiv(Formula a, Formula b) {
  if (a == b) return tt();
  if (a.is_tt()) return b;
  if (b.is_tt()) return a;
  if (a.is_ff()) return Not(b);
  if (b.is_ff()) return Not(a);
  if (Not(a) == b) return ff();
  if (b < a) std::swap(a, b);
  const Node* kids[] = {a.node_, b.node_};
  return Factory::get().intern(Op::kEquiv, kids, nullptr);
}

Formula Formula::U(Formula a, Formula b) {
  if (b.is_constant() || a == b) return b;
  if (a.is_ff()) return b;
  if (a.is_tt()) return F(b);
  const Node* kids[] = {a.node_, b.node_};
  return Factory::get().intern(Op::kU, kids, nullptr);
}

Formula Formula::R(Formula a, Formula b) {
  if (b.is_constant() || a == b) return b;
  if (a.is_tt()) return b;
  if (a.is_ff()) return G(b);
  const Node* kids[] = {a.node_, b.node_};
  return Factory::get().intern(Op::kR, kids, nullptr);
}

Formula Formula::W(Formula a, Formula b) {
  if (b.is_tt() || a.is_tt()) return tt();
  if (a.is_ff() || a == b) return b;
  if (b.is_ff()) return G(a);
  const Node* kids[] = {a.node_, b.node_};
  return Factory::get().intern(Op::kW, kids, nullptr);
}

Formula Formula::M(Formula a, Formula b) {
  if (b.is_ff() || a.is_ff()) return ff();
  if (a.is_tt() || a == b) return b;
  if (b.is_tt()) return F(a);
  const Node* kids[] = {a.node_, b.node_};
  return Factory::get().intern(Op::kM, kids, nullptr);
}

Formula Formula::make(Op op, std::vector<Formula> c) {
  auto need = [&](std::size_t n) {
    if (c.size() != n)
      throw std::invalid_argument(std::string("operator ") + op_name(op) + " takes " +
                                  std::to_string(n) + " operand(s)");
    for (Formula f : c)
      if (!f) throw std::invalid_argument("null operand");
  };
  switch (op) {
    case Op::kTrue: return tt();
    case Op::kFalse: return ff();
    case Op::kAp: throw std::invalid_argument("make(kAp): use Formula::ap");
    case Op::kNot: need(1); return Not(c[0]);
    case Op::kX: need(1); return X(c[0]);
    case Op::kF: need(1); return F(c[0]);
    case Op::kG: need(1); return G(c[0]);
    case Op::kXor: need(2); return Xor(c[0], c[1]);
    case Op::kImplies: need(2); return Implies(c[0], c[1]);
    case Op::kEquiv: need(2); return Equiv(c[0], c[1]);
    case Op::kU: need(2); return U(c[0], c[1]);
    case Op::kR: need(2); return R(c[0], c[1]);
    case Op::kW: need(2); return W(c[0], c[1]);
    case Op::kM: need(2); return M(c[0], c[1]);
    case Op::kAnd:
    case Op::kOr: break;
  }
  return nary(op, c);
}

Formula Formula::And(std::span<const Formula> fs) { return nary(Op::kAnd, fs); }

Formula Formula::nary(Op op, std::span<const Formula> c) {
  const Op absorbing = op == Op::kAnd ? Op::kFalse : Op::kTrue;
  const Op neutral = op == Op::kAnd ? Op::kTrue : Op::kFalse;
  // A buffer kept between calls (make does not reenter itself).
  thread_local std::vector<const Node*> kids;
  kids.clear();
  for (Formula f : c) {
    if (!f) throw std::invalid_argument("null formula in n-ary operator");
    if (f.kind() == absorbing) return f;
    if (f.kind() == neutral) continue;
    if (f.kind() == op)
      for (const Node* k : f.node_->kids) kids.push_back(k);
    else
      kids.push_back(f.node_);
  }
  auto by_id = [](const Node* a, const Node* b) { return a->id < b->id; };
  std::sort(kids.begin(), kids.end(), by_id);
  kids.erase(std::unique(kids.begin(), kids.end()), kids.end());
  for (const Node* k : kids)
    if (k->op == Op::kNot && std::binary_search(kids.begin(), kids.end(), k->kids[0], by_id))
      return Formula(Factory::get().intern(absorbing, {}, nullptr));
  if (kids.empty()) return Factory::get().intern(neutral, {}, nullptr);
  if (kids.size() == 1) return Formula(kids[0]);
  return Factory::get().intern(op, kids, nullptr);
}

std::vector<Formula> Formula::children() const {
  std::vector<Formula> out;
  out.reserve(node_->kids.size());
  for (const Node* k : node_->kids) out.push_back(Formula(k));
  return out;
}
const Proposition& Formula::prop() const {
  assert(node_->op == Op::kAp);
  return *node_->prop;
}
const std::string& Formula::ap_name() const { return prop().name; }

std::vector<const Proposition*> all_propositions() {
  Factory& f = Factory::get();
  std::lock_guard<std::mutex> lock(f.mu);
  std::vector<const Proposition*> out;
  for (const Proposition& p : f.props) out.push_back(&p);
  return out;
}

std::vector<Formula> atomic_propositions(Formula f) {
  std::vector<Formula> out;
  FlatMap<bool> seen(32);
  // Depth-first, left to right (children pushed in reverse), each node once.
  std::vector<Formula> stack{f};
  while (!stack.empty()) {
    Formula g = stack.back();
    stack.pop_back();
    if (!seen.try_emplace(g.id()).second) continue;
    if (g.kind() == Op::kAp) {
      out.push_back(g);
      continue;
    }
    for (std::size_t i = g.size(); i-- > 0;) stack.push_back(g[i]);
  }
  return out;
}

Formula map_aps(Formula f, const std::function<Formula(Formula)>& leaf_map) {
  std::unordered_map<const Node*, Formula> memo;
  std::function<Formula(Formula)> rec = [&](Formula g) -> Formula {
    auto it = memo.find(g.node());
    if (it != memo.end()) return it->second;
    Formula r;
    if (g.kind() == Op::kAp) {
      r = leaf_map(g);
      if (!r) r = g;
    } else if (g.size() == 0) {
      r = g;
    } else {
      std::vector<Formula> kids;
      for (std::size_t i = 0; i < g.size(); ++i) kids.push_back(rec(g[i]));
      r = Formula::make(g.kind(), std::move(kids));
    }
    memo.emplace(g.node(), r);
    return r;
  };
  return rec(f);
}

}  // namespace vrpc::ltl
