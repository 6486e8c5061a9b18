# Test suites. Labels: `unit` (fast, also run under ASan/UBSan), `validation` (analytic answers,
# default suite), `long` (large grids and long runs, excluded from the default suite), and
# `sanitize` on a few small validation tests, one per module (mesher_fill_test, poisson_box_test,
# coupling_rigid_body_test, identify_sindy_test; under a second in Release), so that the
# ASan/UBSan build can also run validation code: `ctest -L "unit|sanitize"`.
include(GoogleTest)

# Helpers shared by the tests (scratch directories, files, child processes): tests/support/*.hpp,
# included as "support/<name>.hpp".
add_library(sloshkit_test_support INTERFACE)
target_include_directories(sloshkit_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# sloshkit_add_test(NAME n SOURCES s... LIBS l... LABELS lab... [TIMEOUT seconds] [RUNS_SLOSH])
# RUNS_SLOSH: the test runs the slosh binary (support/run_slosh.hpp): builds it first and defines
# SLOSH_BINARY and SLOSHKIT_SOURCE_DIR.
function(sloshkit_add_test)
  cmake_parse_arguments(T "RUNS_SLOSH" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} sloshkit_test_support GTest::gtest
    GTest::gtest_main sloshkit_warnings)
  if(T_RUNS_SLOSH)
    add_dependencies(${T_NAME} slosh)
    target_compile_definitions(${T_NAME} PRIVATE SLOSH_BINARY="$<TARGET_FILE:slosh>"
      SLOSHKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
  # Passive OpenMP waiting: ctest -j2 runs two 2-thread tests on 2 cores, and spinning threads
  # then steal the cores their partners need (seen: 380 ms instead of 9 ms per advection step).
  # gtest_discover_tests flattens PROPERTIES (CMake 3.25), so a list of labels would break the
  # property pairs: it gets the first label, and with several a script run after the discovered
  # tests' own (TEST_INCLUDE_FILES, in order) sets them all on the test list it defines.
  list(GET T_LABELS 0 first_label)
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${first_label}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "OMP_WAIT_POLICY=passive" DISCOVERY_TIMEOUT 60)
  list(LENGTH T_LABELS label_count)
  if(label_count GREATER 1)
    set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}_labels.cmake")
    file(WRITE "${labels_file}" "if(DEFINED ${T_NAME}_TESTS)\n  set_tests_properties("
      "\${${T_NAME}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
  endif()
endfunction()

foreach(module table mesher vof_solver coupling identify sizing cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
