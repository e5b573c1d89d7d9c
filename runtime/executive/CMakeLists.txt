# vrpc_executive: NBA tracking, subgoals, greedy and gate rebinding, NBA
# re-routing, local navigation, the event log, the run loop.
vrpc_module(vrpc_executive vrpc_bundle vrpc_spec vrpc_automata vrpc_world vrpc_perception vrpc_control vrpc_backends)
