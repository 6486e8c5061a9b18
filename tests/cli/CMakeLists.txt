sloshkit_add_test(NAME cli_case_loader_test SOURCES case_loader_test.cpp
  LIBS sloshkit::case_file LABELS unit)
sloshkit_add_test(NAME cli_output_files_test SOURCES output_files_test.cpp
  LIBS sloshkit::case_file LABELS unit)

# Tests that run the slosh binary itself.
sloshkit_add_test(NAME cli_slosh_command_test SOURCES slosh_command_test.cpp LABELS unit)
add_dependencies(cli_slosh_command_test slosh)
target_compile_definitions(cli_slosh_command_test PRIVATE SLOSH_BINARY="$<TARGET_FILE:slosh>"
  SLOSHKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

sloshkit_add_test(NAME cli_mesh_spicesat_test SOURCES mesh_spicesat_test.cpp
  LIBS sloshkit::case_file nlohmann_json::nlohmann_json LABELS validation)
add_dependencies(cli_mesh_spicesat_test slosh)
target_compile_definitions(cli_mesh_spicesat_test PRIVATE SLOSH_BINARY="$<TARGET_FILE:slosh>"
  SLOSHKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# End-to-end tests of the ops subcommands (batch, sweep, sizing, report) through the slosh binary.
foreach(ops_test batch_test report_test)
  sloshkit_add_test(NAME cli_${ops_test} SOURCES ${ops_test}.cpp ops_test_support.cpp
    LIBS sloshkit::sizing LABELS unit TIMEOUT 120)
  target_compile_definitions(cli_${ops_test} PRIVATE SLOSH_EXECUTABLE="$<TARGET_FILE:slosh>")
  add_dependencies(cli_${ops_test} slosh)
endforeach()

# The SPICEsat reference cases load and validate (no run); their pads fit the tank.
sloshkit_add_test(NAME cli_spicesat_cases_test SOURCES spicesat_cases_test.cpp
  LIBS sloshkit::case_file sloshkit::vof_solver LABELS unit)
target_compile_definitions(cli_spicesat_cases_test PRIVATE SLOSHKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
