# vrpc_gen: seeded generators of maps and true worlds (scenarios) for tests
# and benchmarks (docs/GENERATED_WORLDS.md). Only tests/ and bench/ link it;
# no compiler or runtime library may depend on it.
add_library(vrpc_gen STATIC map_generator.cc world_generator.cc generated_files.cc placement.cc
                            reach_grid.cc)
target_link_libraries(vrpc_gen PUBLIC vrpc_world vrpc_backends vrpc_common)

# gen_world MAP_SEED [WORLD_SEED] DIR: the files and an SVG picture, to look at.
add_executable(gen_world gen_world_main.cc)
target_link_libraries(gen_world PRIVATE vrpc_gen)
