// The process-wide BDD variable dictionary: one BuDDy variable per atomic
// proposition. BuDDy is a global, single-threaded library; every function
// here and every `bdd` value must be used from one thread at a time
// (automata/guard.h converts guards to plain cubes for other threads).
#pragma once

#include <bdd.h>

#include <string>
#include <vector>

#include "compiler/ltl/formula.h"

namespace vrpc::automata {

/// Initializes BuDDy once (idempotent) with quiet garbage collection.
void ensure_bdd_init();

/// The BDD variable of proposition `ap` (an `Op::kAp` formula), allocated on
/// first use.
int bdd_var(ltl::Formula ap);
/// Number of BDD variables allocated to propositions so far: variables
/// [0, n) are propositions. Algorithms may use variables >= n as scratch
/// space (extending bdd_varnum as needed) while they allocate no proposition.
int bdd_num_ap_vars();
/// The proposition of a BDD variable allocated by bdd_var.
ltl::Formula bdd_var_ap(int var);
/// `bdd_ithvar(bdd_var(ap))`.
bdd bdd_of_ap(ltl::Formula ap);

/// The BDD of a Boolean formula (throws std::invalid_argument if temporal).
bdd bdd_of_boolean(ltl::Formula f);

/// A Boolean formula for a BDD, as an irredundant sum of products
/// (Minato–Morreale ISOP), children ordered so the output is deterministic.
ltl::Formula boolean_of_bdd(const bdd& b);

/// Prints a guard in Spot syntax (`a & !b | c`, `1`, `0`).
std::string bdd_to_string(const bdd& b);

}  // namespace vrpc::automata
