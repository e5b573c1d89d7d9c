# runtime/: modules built so far (see runtime/README.md).
add_subdirectory(model)
