vrpc_module(vrpc_front vrpc_spec vrpc_world vrpc_common)
