# verify/: independent re-checks. Never links the planner it checks.
vrpc_module(vrpc_verify vrpc_automata vrpc_ltl vrpc_spec vrpc_world vrpc_bundle vrpc_front)
