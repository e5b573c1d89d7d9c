# Support code shared by the tests and the benchmarks: the seeded random
# mission generator (mission_gen.h) and the cross-examination of one
# mission's compile answer by verify, lint, the map-restricted automaton and
# the reference planner (mission_property.h).
add_library(vrpc_mission_gen STATIC mission_gen.cc mission_property.cc)
target_link_libraries(vrpc_mission_gen PUBLIC vrpc_pipeline vrpc_verify vrpc_planner vrpc_spec
                                              vrpc_world vrpc_ltl)
