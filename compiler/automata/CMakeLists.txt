vrpc_module(vrpc_automata vrpc_ltl buddy::bdd)
