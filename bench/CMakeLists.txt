# bench_ltl: the LTL -> Büchi translator against the LTL2BA and Spot -B
# reference sizes of /work/shared/bench/ltl (see bench/ltl_bench.cc).
add_executable(bench_ltl ltl_bench.cc)
target_link_libraries(bench_ltl PRIVATE vrpc_automata vrpc_ltl)
if(TARGET vrpc_spec AND EXISTS ${PROJECT_SOURCE_DIR}/compiler/spec/parse.h)
  target_link_libraries(bench_ltl PRIVATE vrpc_spec)
  target_compile_definitions(bench_ltl PRIVATE VRPC_HAVE_SPEC_PARSE=1)
endif()
target_compile_definitions(bench_ltl PRIVATE
                           VRPC_LTL_BENCH_DIR="${PROJECT_SOURCE_DIR}/../shared/bench/ltl")

# bench_planner: TL-RRT* against the grid-roadmap reference optimum on the
# paper's maps (see bench/planner_bench.cc).
add_executable(bench_planner planner_bench.cc)
target_link_libraries(bench_planner PRIVATE vrpc_planner vrpc_spec vrpc_world)
target_compile_definitions(bench_planner PRIVATE VRPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench_perception: the per-frame perception pipeline on a rendered 320×240
# frame and DBSCAN on 50k points (see bench/bench_perception.cc).
add_executable(bench_perception bench_perception.cc)
target_link_libraries(bench_perception PRIVATE vrpc_perception)

# bench_locomotion: the MuJoCo A1 against the locomotion targets (see bench/bench_locomotion.cc).
add_executable(bench_locomotion bench_locomotion.cc)
target_link_libraries(bench_locomotion PRIVATE vrpc_backends vrpc_control vrpc_world)
target_compile_definitions(bench_locomotion PRIVATE VRPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench_detector: the darknet YOLO detector on a darknet image list: per-class
# AP, mAP@IoU and latency per frame (see bench/bench_detector.cc).
add_executable(bench_detector bench_detector.cc)
target_link_libraries(bench_detector PRIVATE vrpc_perception)

# bench_search_coverage: region search by coverage on the shipped maps: observe() per frame,
# next_viewpoint(), greedy searches per region and the choice rule (see bench/bench_search_coverage.cc).
add_executable(bench_search_coverage bench_search_coverage.cc)
target_link_libraries(bench_search_coverage PRIVATE vrpc_executive vrpc_backends vrpc_world)
target_compile_definitions(bench_search_coverage PRIVATE VRPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench_missions: random missions on the shipped maps, every compile answer
# cross-examined by verify, lint, the map-restricted automaton and the
# reference planner (see bench/mission_bench.cc).
add_executable(bench_missions mission_bench.cc)
target_link_libraries(bench_missions PRIVATE vrpc_mission_gen)
target_compile_definitions(bench_missions PRIVATE VRPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench_product: the executive's product of the NBA with the navigation grid: field updates,
# routes, a step's navigation, the accepting-cycle check, the shield, the set-up of a run
# (see bench/bench_product.cc).
add_executable(bench_product bench_product.cc)
target_link_libraries(bench_product PRIVATE vrpc_executive vrpc_pipeline)
target_compile_definitions(bench_product PRIVATE VRPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench_runtime_missions: random missions on the shipped and generated maps, compiled, verified
# and run in randomized worlds, every run judged against the oracle (see
# bench/runtime_missions_bench.cc).
add_executable(bench_runtime_missions runtime_missions_bench.cc)
target_link_libraries(bench_runtime_missions PRIVATE vrpc_runtime_trial)
target_compile_definitions(bench_runtime_missions PRIVATE VRPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
