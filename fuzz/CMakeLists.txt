# Fuzzing of the readers of user files (docs/robustness.md); never part of the default build of
# the tests except the short run registered in tests/cli.

add_library(sloshkit_fuzz_inputs STATIC fuzz_inputs.cpp)
target_link_libraries(sloshkit_fuzz_inputs PUBLIC sloshkit::case_file sloshkit::coupling
  sloshkit::identify sloshkit::sizing PRIVATE sloshkit_warnings)

# The seeded mutation loop (no libFuzzer needed).
add_executable(mutation_fuzz mutation_fuzz.cpp)
target_link_libraries(mutation_fuzz PRIVATE sloshkit_fuzz_inputs sloshkit_warnings)
