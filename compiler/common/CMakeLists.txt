vrpc_module(vrpc_common)
