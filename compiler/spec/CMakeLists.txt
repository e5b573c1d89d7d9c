vrpc_module(vrpc_spec vrpc_ltl vrpc_common)
