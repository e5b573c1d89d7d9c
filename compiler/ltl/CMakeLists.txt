vrpc_module(vrpc_ltl vrpc_common)
