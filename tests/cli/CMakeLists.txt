# Golden runs of the vrpc binary: every directory under cases/ holds
#   cmd     the arguments (one line, shell words; run from the repository root)
#   exit    the expected exit code
#   stdout  expected standard output (optional; timings masked as "N ms" / "N us")
#   stderr  expected standard error (optional)
# Regenerate a case's expectations with: tests/cli/run_case.sh --update build/bin/vrpc tests/cli/cases/NAME
file(GLOB cases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*)
foreach(dir ${cases})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    add_test(NAME cli.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:vrpc> ${dir}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli.${name} PROPERTIES LABELS cli)
  endif()
endforeach()
