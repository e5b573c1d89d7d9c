# compiler/: one static library per module (directory = namespace = target).
add_subdirectory(common)
add_subdirectory(ltl)
add_subdirectory(spec)
add_subdirectory(automata)
add_subdirectory(world)
add_subdirectory(planner)
add_subdirectory(cli)
