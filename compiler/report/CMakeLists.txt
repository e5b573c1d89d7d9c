# vrpc_report: self-contained HTML reports of bundles and runs (inline SVG
# maps, automata laid out by graphviz's `dot`, convergence plots).
vrpc_module(vrpc_report vrpc_bundle vrpc_automata vrpc_world vrpc_common nlohmann_json::nlohmann_json)
