vrpc_module(vrpc_verify vrpc_automata vrpc_ltl)
