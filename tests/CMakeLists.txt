# One gtest executable per module directory, from every *_test.cc in it.
function(vrpc_test_dir name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_test.cc)
  if(srcs)
    add_executable(test_${name} ${srcs})
    target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${name} PRIVATE VRPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    VRPC_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${name})
  endif()
endfunction()

vrpc_test_dir(common vrpc_common)
vrpc_test_dir(ltl vrpc_ltl vrpc_automata)
vrpc_test_dir(spec vrpc_spec)
vrpc_test_dir(automata vrpc_automata vrpc_spec vrpc_verify)
vrpc_test_dir(verify vrpc_verify vrpc_automata vrpc_spec vrpc_pipeline)
vrpc_test_dir(cli vrpc_spec vrpc_automata)
vrpc_test_dir(world vrpc_world)
vrpc_test_dir(planner vrpc_planner vrpc_verify)
vrpc_test_dir(bundle vrpc_bundle)
vrpc_test_dir(pipeline vrpc_pipeline vrpc_verify)
vrpc_test_dir(model vrpc_model)

if(TARGET vrpc)
  add_subdirectory(cli)
endif()
