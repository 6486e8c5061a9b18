sloshkit_add_test(NAME cli_case_loader_test SOURCES case_loader_test.cpp
  LIBS sloshkit::case_file LABELS unit)
sloshkit_add_test(NAME cli_output_files_test SOURCES output_files_test.cpp
  LIBS sloshkit::case_file LABELS unit)

# Tests that run the slosh binary itself.
sloshkit_add_test(NAME cli_slosh_command_test SOURCES slosh_command_test.cpp LABELS unit
  RUNS_SLOSH)

sloshkit_add_test(NAME cli_mesh_spicesat_test SOURCES mesh_spicesat_test.cpp
  LIBS sloshkit::case_file nlohmann_json::nlohmann_json LABELS validation RUNS_SLOSH)

# The pendulum plant reading the spring-mass file of `slosh identify` (written by identify's writer).
sloshkit_add_test(NAME cli_pendulum_model_file_test SOURCES pendulum_model_file_test.cpp
  LIBS sloshkit::identify LABELS validation RUNS_SLOSH TIMEOUT 120)

# End-to-end tests of the ops subcommands (batch, sweep, sizing, report) through the slosh binary.
foreach(ops_test batch_test report_test)
  sloshkit_add_test(NAME cli_${ops_test} SOURCES ${ops_test}.cpp ops_test_support.cpp
    LIBS sloshkit::sizing LABELS unit TIMEOUT 120 RUNS_SLOSH)
endforeach()

# The identification campaign on a tiny EMM-plant plan (in process, the cases run by slosh).
# TIMEOUT: about 11 s in Release, 160 s in the ASan/UBSan Debug build.
sloshkit_add_test(NAME cli_campaign_test SOURCES campaign_test.cpp
  LIBS sloshkit_campaign tomlplusplus::tomlplusplus LABELS unit TIMEOUT 600 RUNS_SLOSH)

# The campaign's coupled free run and recommendation rule on synthetic histories (no slosh run).
sloshkit_add_test(NAME cli_campaign_coupled_run_test SOURCES campaign_coupled_run_test.cpp
  LIBS sloshkit_campaign LABELS unit)

# The SPICEsat reference cases load and validate (no run); their pads fit the tank.
sloshkit_add_test(NAME cli_spicesat_cases_test SOURCES spicesat_cases_test.cpp
  LIBS sloshkit::case_file sloshkit::vof_solver LABELS unit)
target_compile_definitions(cli_spicesat_cases_test PRIVATE SLOSHKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The bad-input and fault catalogue through the slosh binary. TIMEOUT: a probe that hangs fails on
# the limit; the probes take seconds in Release, 42 s together in the ASan/UBSan Debug build, and
# the stop-signal restart about 310 s there.
sloshkit_add_test(NAME cli_bad_input_catalogue_test SOURCES bad_input_catalogue_test.cpp
  LABELS unit TIMEOUT 900 RUNS_SLOSH)

# `slosh spectrum` through the binary: JSON against the library, SVG, exit status 2 on bad input.
sloshkit_add_test(NAME cli_spectrum_command_test SOURCES spectrum_command_test.cpp
  LIBS sloshkit::identify nlohmann_json::nlohmann_json LABELS unit RUNS_SLOSH)

# The report's liquid pictures in process: snapshot reader, tank outline, facet order and colour,
# size budget, the section of a case with snapshots.
sloshkit_add_test(NAME cli_liquid_pictures_test SOURCES liquid_pictures_test.cpp
  LIBS sloshkit_cli_ops sloshkit::vof_solver sloshkit::case_file LABELS unit)
target_compile_definitions(cli_liquid_pictures_test PRIVATE SLOSHKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The SVG line plotter of the reports, identify, spectrum and the campaign, in process.
sloshkit_add_test(NAME cli_svg_plot_test SOURCES svg_plot_test.cpp LIBS sloshkit_cli_ops LABELS unit)

# The report's pad map in process: pads on their part of the unrolled wall, colours by reading.
sloshkit_add_test(NAME cli_pad_map_test SOURCES pad_map_test.cpp LIBS sloshkit_cli_ops LABELS unit)

# The report in headless Chromium (skipped when /usr/bin/chromium is missing): no script error,
# the scrubber ran, the pictures are on the screenshot (decoded with zlib).
find_package(ZLIB REQUIRED)
sloshkit_add_test(NAME cli_report_browser_test SOURCES report_browser_test.cpp
  LIBS sloshkit::vof_solver sloshkit::case_file ZLIB::ZLIB LABELS validation TIMEOUT 300
  RUNS_SLOSH)

# Faults through the slosh binary: kill -9 of a run and of a batch then resumed (outputs byte for
# byte against uninterrupted ones), a full tmpfs (skipped where mounting is not permitted).
# TIMEOUT: a hung run fails on the limit; the kill-and-restart test runs the 100 s EMM case up to
# 16 times, 3 s in Release and 103 s alone in the ASan/UBSan Debug build (more beside another test).
sloshkit_add_test(NAME cli_fault_test SOURCES fault_test.cpp LABELS unit TIMEOUT 600 RUNS_SLOSH)

# A short seeded mutation run over the case loader and the CSV readers (docs/robustness.md gives
# the long one); fails on an undocumented exception or an input slower than 1 s.
file(GLOB fuzz_case_seeds ${PROJECT_SOURCE_DIR}/cases/*/case.toml
  ${PROJECT_SOURCE_DIR}/cases/*/base/case.toml)
file(GLOB fuzz_csv_seeds ${PROJECT_SOURCE_DIR}/fuzz/seeds/*.csv)
add_test(NAME cli_mutation_fuzz_short COMMAND mutation_fuzz --count 2000 --seed 20
  ${fuzz_case_seeds} ${fuzz_csv_seeds})
set_tests_properties(cli_mutation_fuzz_short PROPERTIES LABELS unit TIMEOUT 60)

# The coupled simulation of a case built in process (cli/src/case_simulation.hpp): plant, I_sat,
# wet centre of mass, frozen liquid mass and controller period of an EMM and a CFD case.
sloshkit_add_test(NAME cli_case_simulation_test SOURCES case_simulation_test.cpp
  LIBS sloshkit_run LABELS unit)
target_compile_definitions(cli_case_simulation_test PRIVATE SLOSHKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `slosh run` with the nonlinear EMM file `slosh campaign` writes.
sloshkit_add_test(NAME cli_nonlinear_emm_model_file_test SOURCES nonlinear_emm_model_file_test.cpp
  LIBS sloshkit::identify LABELS validation RUNS_SLOSH TIMEOUT 120)

# The NARX plant reading the model file of `slosh campaign` (written by identify's writer).
sloshkit_add_test(NAME cli_narx_plant_test SOURCES narx_plant_test.cpp
  LIBS sloshkit::identify LABELS validation RUNS_SLOSH TIMEOUT 120)
