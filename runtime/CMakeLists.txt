# runtime/: see README.md. Order follows the dependencies.
add_subdirectory(model)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(backends)
add_subdirectory(executive)
