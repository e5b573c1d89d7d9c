# The `vrpc` command: thin mains over the libraries.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(vrpc ${srcs})
target_link_libraries(vrpc PRIVATE vrpc_executive vrpc_backends vrpc_control vrpc_perception vrpc_pipeline vrpc_report vrpc_verify vrpc_spec vrpc_automata vrpc_common CLI11::CLI11)
