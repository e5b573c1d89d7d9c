find_package(ompl REQUIRED)
vrpc_module(vrpc_planner vrpc_automata vrpc_world vrpc_ltl ${OMPL_LIBRARIES})
target_include_directories(vrpc_planner SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
