# Support code shared by the tests and the benchmarks; no compiler or runtime
# library may depend on it.

# vrpc_gen: seeded generators of maps and true worlds (scenarios)
# (docs/GENERATED_WORLDS.md).
add_library(vrpc_gen STATIC map_generator.cc world_generator.cc generated_files.cc placement.cc
                            reach_grid.cc)
target_link_libraries(vrpc_gen PUBLIC vrpc_world vrpc_backends vrpc_common)

# gen_world MAP_SEED [WORLD_SEED] DIR: the files and an SVG picture, to look at.
add_executable(gen_world gen_world_main.cc)
target_link_libraries(gen_world PRIVATE vrpc_gen)

# vrpc_mission_gen: the seeded random mission generator (mission_gen.h) and
# the cross-examination of one mission's compile answer by verify, lint, the
# map-restricted automaton and the reference planner (mission_property.h).
add_library(vrpc_mission_gen STATIC mission_gen.cc mission_property.cc)
target_link_libraries(vrpc_mission_gen PUBLIC vrpc_pipeline vrpc_verify vrpc_planner vrpc_spec
                                              vrpc_world vrpc_ltl)

# vrpc_runtime_trial: random missions compiled, verified and run in randomized
# worlds, every run judged against the oracle (runtime_trial.h).
add_library(vrpc_runtime_trial STATIC runtime_trial.cc)
target_link_libraries(vrpc_runtime_trial PUBLIC vrpc_mission_gen vrpc_gen vrpc_executive vrpc_pipeline
                                                vrpc_verify)
