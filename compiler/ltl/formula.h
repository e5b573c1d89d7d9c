// Interned, immutable LTL formulas (hash-consed as in Spot): equality is
// pointer equality, ordering is by a stable creation id, and the cheap
// rewrites (`!!a` -> `a`, `F F a` -> `F a`, flattening and sorting of `&`/`|`)
// happen in the builders, so every formula is built in a canonical shape.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vrpc::ltl {

/// The operators. Boolean n-ary `And`/`Or` keep their children sorted by id.
enum class Op : std::uint8_t {
  kFalse,    ///< constant false
  kTrue,     ///< constant true
  kAp,       ///< atomic proposition
  kNot,      ///< !f
  kX,        ///< X f (next)
  kF,        ///< F f (eventually)
  kG,        ///< G f (globally)
  kAnd,      ///< f1 & ... & fn (n >= 2)
  kOr,       ///< f1 | ... | fn (n >= 2)
  kXor,      ///< f xor g
  kImplies,  ///< f -> g
  kEquiv,    ///< f <-> g
  kU,        ///< f U g (strong until)
  kR,        ///< f R g (weak release)
  kW,        ///< f W g (weak until)
  kM,        ///< f M g (strong release)
};

/// Name of an operator as Spot spells it ("U", "&", "G", ...).
const char* op_name(Op op);

struct Proposition;
struct Node;

/// A handle on an interned formula node. A default-constructed Formula is
/// null (tests false under `operator bool`); every builder returns non-null.
/// Formulas are never freed: they live as long as the process.
class Formula {
 public:
  Formula() = default;

  // ---- builders (each applies the trivial identities) ----
  static Formula tt();
  static Formula ff();
  /// A plain atomic proposition (a region, or a free name).
  static Formula ap(std::string_view name);
  /// An object proposition `cls^{binding}`; `binding` is a Boolean formula
  /// over region propositions, or tt() / null for "anywhere" (then the result
  /// is the plain proposition `cls`). Each distinct (class, binding) pair is
  /// one proposition.
  static Formula object(std::string_view cls, Formula binding);
  static Formula Not(Formula f);
  static Formula X(Formula f);
  static Formula F(Formula f);
  static Formula G(Formula f);
  static Formula And(std::vector<Formula> fs);
  static Formula Or(std::vector<Formula> fs);
  static Formula And(Formula a, Formula b) { return And(std::vector<Formula>{a, b}); }
  static Formula Or(Formula a, Formula b) { return Or(std::vector<Formula>{a, b}); }
  static Formula Xor(Formula a, Formula b);
  static Formula Implies(Formula a, Formula b);
  static Formula Equiv(Formula a, Formula b);
  static Formula U(Formula a, Formula b);
  static Formula R(Formula a, Formula b);
  static Formula W(Formula a, Formula b);
  static Formula M(Formula a, Formula b);
  /// Builds by operator: unary ops take one child, binary two, And/Or any.
  static Formula make(Op op, std::vector<Formula> children);
  /// And over a range of formulas (no vector to give away).
  static Formula And(std::span<const Formula> fs);

  // ---- inspection ----
  explicit operator bool() const { return node_ != nullptr; }
  inline Op kind() const;
  /// Number of children.
  inline std::size_t size() const;
  /// The i-th child.
  inline Formula operator[](std::size_t i) const;
  std::vector<Formula> children() const;
  class Kids;
  /// The children as a range, without copying them (for range-for).
  inline Kids kids() const;
  /// Stable creation id: orders formulas deterministically across a run.
  inline std::uint32_t id() const;
  bool is_tt() const { return kind() == Op::kTrue; }
  bool is_ff() const { return kind() == Op::kFalse; }
  bool is_constant() const { return kind() == Op::kTrue || kind() == Op::kFalse; }
  /// The proposition of an `Op::kAp` node.
  const Proposition& prop() const;
  /// Shorthand for prop().name.
  const std::string& ap_name() const;
  /// A literal: an AP or the negation of one.
  inline bool is_literal() const;

  // ---- syntactic classes, computed once per node ----
  /// No temporal operator.
  inline bool is_boolean() const;
  /// In negation normal form: only literals under `!`, no xor/->/<->.
  inline bool is_nnf() const;
  /// Pure eventuality (Etessami–Holzmann): f ≡ F f syntactically.
  inline bool is_eventual() const;
  /// Purely universal: f ≡ G f syntactically.
  inline bool is_universal() const;
  /// Syntactic safety (no U, F, M in NNF polarity sense).
  inline bool is_syntactic_safety() const;
  /// Syntactic guarantee (co-safety).
  inline bool is_syntactic_guarantee() const;
  /// Syntactic obligation (Boolean combination of the two).
  inline bool is_syntactic_obligation() const;
  /// Number of nodes in the formula tree (not DAG).
  inline std::size_t length() const;
  /// A 64-bit summary of the propositions in the formula: bit (index % 64)
  /// of each. Formulas with disjoint masks share no proposition.
  inline std::uint64_t ap_mask() const;
  /// Whether a `true` or `false` node occurs in the formula.
  inline bool has_constant() const;

  friend bool operator==(Formula a, Formula b) { return a.node_ == b.node_; }
  friend bool operator!=(Formula a, Formula b) { return a.node_ != b.node_; }
  /// Orders by creation id (deterministic; not a semantic order).
  friend bool operator<(Formula a, Formula b) { return a.id() < b.id(); }

  const Node* node() const { return node_; }

 private:
  explicit Formula(const Node* n) : node_(n) {}
  /// And / Or of `c` (flattened, sorted, deduplicated, constants folded).
  static Formula nary(Op op, std::span<const Formula> c);
  friend struct Factory;
  const Node* node_ = nullptr;
};

/// An atomic proposition. Plain propositions have kind kRegion-or-free and no
/// binding; object propositions carry their class and binding.
struct Proposition {
  std::string name;          ///< canonical printed name: `room_a`, `doctor`, `doctor^{room_b | room_c}`
  std::string object_class;  ///< for objects: the class (`doctor`); empty for plain names
  Formula binding;           ///< for bound objects: Boolean formula over regions; null otherwise
  std::uint32_t index = 0;   ///< dense index of the proposition in creation order
  std::string spot_text;     ///< as printed in Spot syntax (ap_to_string), set at creation
  /// True for `cls^{...}` propositions (a bound object).
  bool is_bound_object() const { return static_cast<bool>(binding); }
};

/// An interned node. Created only by the formula factory (formula.cc);
/// never freed. Defined here so that Formula's accessors inline.
struct Node {
  Op op;
  std::uint32_t id;
  std::size_t hash;
  std::vector<const Node*> kids;
  const Proposition* prop = nullptr;
  std::uint32_t length = 1;
  std::uint64_t ap_mask = 0;  // bit (index % 64) of each proposition in the formula
  bool has_constant = false;  // a true or false node in the formula
  // Syntactic classes.
  bool boolean = false, nnf = false, eventual = false, universal = false;
  bool safety = false, guarantee = false, obligation = false;
};

/// The range of Formula::kids().
class Formula::Kids {
 public:
  class iterator {
   public:
    explicit iterator(const Node* const* p) : p_(p) {}
    Formula operator*() const { return Formula(*p_); }
    iterator& operator++() {
      ++p_;
      return *this;
    }
    bool operator!=(const iterator& o) const { return p_ != o.p_; }

   private:
    const Node* const* p_;
  };
  explicit Kids(const std::vector<const Node*>& kids) : kids_(kids) {}
  iterator begin() const { return iterator(kids_.data()); }
  iterator end() const { return iterator(kids_.data() + kids_.size()); }

 private:
  const std::vector<const Node*>& kids_;
};

Formula::Kids Formula::kids() const { return Kids(node_->kids); }
Op Formula::kind() const { return node_->op; }
std::size_t Formula::size() const { return node_->kids.size(); }
Formula Formula::operator[](std::size_t i) const { return Formula(node_->kids.at(i)); }
std::uint32_t Formula::id() const { return node_ ? node_->id : UINT32_MAX; }
bool Formula::is_literal() const {
  return node_->op == Op::kAp || (node_->op == Op::kNot && node_->kids[0]->op == Op::kAp);
}
bool Formula::is_boolean() const { return node_->boolean; }
bool Formula::is_nnf() const { return node_->nnf; }
bool Formula::is_eventual() const { return node_->eventual; }
bool Formula::is_universal() const { return node_->universal; }
bool Formula::is_syntactic_safety() const { return node_->safety; }
bool Formula::is_syntactic_guarantee() const { return node_->guarantee; }
bool Formula::is_syntactic_obligation() const { return node_->obligation; }
std::size_t Formula::length() const { return node_->length; }
std::uint64_t Formula::ap_mask() const { return node_->ap_mask; }
bool Formula::has_constant() const { return node_->has_constant; }

/// Every proposition created so far, in creation order (index order).
std::vector<const Proposition*> all_propositions();

/// The atomic propositions of `f`, ordered by first occurrence (left to right).
std::vector<Formula> atomic_propositions(Formula f);

/// Rebuilds `f` with every atomic proposition `p` replaced by `leaf_map(p)`
/// (kept as it is where leaf_map returns a null Formula).
Formula map_aps(Formula f, const std::function<Formula(Formula)>& leaf_map);

}  // namespace vrpc::ltl

template <>
struct std::hash<vrpc::ltl::Formula> {
  std::size_t operator()(vrpc::ltl::Formula f) const noexcept {
    return std::hash<const void*>()(f.node());
  }
};
