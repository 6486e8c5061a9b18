# Fuzzing of the readers of user files (docs/robustness.md); never part of the default build of
# the tests except the short run registered in tests/cli.

add_library(sloshkit_fuzz_inputs STATIC fuzz_inputs.cpp)
target_link_libraries(sloshkit_fuzz_inputs PUBLIC sloshkit::case_file sloshkit::coupling
  sloshkit::identify PRIVATE sloshkit_warnings)

# The seeded mutation loop (no libFuzzer needed).
add_executable(mutation_fuzz mutation_fuzz.cpp)
target_link_libraries(mutation_fuzz PRIVATE sloshkit_fuzz_inputs sloshkit_warnings)

# libFuzzer targets (clang only). Configure a separate tree with the libraries instrumented:
#   CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSLOSHKIT_FUZZ=ON \
#     -DSLOSHKIT_SANITIZE=ON -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link
option(SLOSHKIT_FUZZ "Build the libFuzzer targets fuzz_case_file and fuzz_history_csv (clang)" OFF)
if(SLOSHKIT_FUZZ)
  foreach(target fuzz_case_file fuzz_history_csv)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE sloshkit_fuzz_inputs sloshkit_warnings)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
