vrpc_module(vrpc_bundle vrpc_common nlohmann_json::nlohmann_json)
