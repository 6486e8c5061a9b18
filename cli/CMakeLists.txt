# The `slosh` command: thin subcommands on top of the module libraries, and the case-file library
# (schema, loader, resolved.toml, atomic outputs) that the subcommands and the tests share.
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sloshkit/version.hpp @ONLY)
# The git hash, refreshed at every build (rewritten only when it changes).
add_custom_target(sloshkit_git_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/sloshkit/git_version.hpp
    -P ${PROJECT_SOURCE_DIR}/cmake/SloshkitGitVersion.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/sloshkit/git_version.hpp
  COMMENT "git version" VERBATIM)

add_library(sloshkit_case
  src/case.cpp
  src/case_checks.cpp
  src/case_loader.cpp
  src/case_schema.cpp
  src/mesher_inputs.cpp
  src/nearest_name.cpp
  src/output_files.cpp
  src/parameter.cpp
  src/resolved_toml.cpp
  src/schema_printer.cpp
)
add_library(sloshkit::case_file ALIAS sloshkit_case)
target_include_directories(sloshkit_case PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sloshkit_case PUBLIC Eigen3::Eigen sloshkit::mesher
  PRIVATE sloshkit::coupling tomlplusplus::tomlplusplus sloshkit_warnings)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_executable(slosh
  src/main.cpp
  src/command_support.cpp
  src/cmd_check.cpp
  src/cmd_mesh.cpp
  src/cmd_run.cpp
  src/cmd_identify.cpp
  src/cmd_schema.cpp
  src/cmd_spectrum.cpp
)
target_include_directories(slosh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(slosh PRIVATE sloshkit::case_file sloshkit::mesher sloshkit::vof_solver
  sloshkit::coupling sloshkit::identify CLI11::CLI11 nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  tomlplusplus::tomlplusplus
  sloshkit_warnings)

# Operations: batch runner, sweeps, sizing and reports (a library so the tests can reach it).
add_library(sloshkit_cli_ops STATIC
  src/case_pads.cpp
  src/report/pad_map.cpp
  src/cmd_batch.cpp
  src/cmd_sizing.cpp
  src/cmd_report.cpp
  src/batch/file_text.cpp
  src/batch/case_inputs.cpp
  src/batch/case_status.cpp
  src/batch/runner.cpp
  src/stop_signals.cpp
  src/batch/summary.cpp
  src/batch/slurm.cpp
  src/batch/sweep.cpp
  src/batch/run_arguments.cpp
  src/report/svg_plot.cpp
  src/report/html_report.cpp
  src/report/case_spacecraft.cpp
  src/report/case_summary.cpp
  src/report/interface_snapshots.cpp
  src/report/interface_picture.cpp
  src/report/tank_outline.cpp
  src/report/liquid_pictures.cpp
  src/report/wall_clip.cpp
)
target_include_directories(sloshkit_cli_ops PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sloshkit_cli_ops PUBLIC sloshkit::sizing sloshkit::case_file sloshkit::coupling
  CLI11::CLI11 PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json sloshkit_warnings)
target_link_libraries(slosh PRIVATE sloshkit_cli_ops)

# The coupled run of a case: the simulation builder, the plant model files, the checkpoint file and
# the run's observers (a library so the tests can build a case's simulation in process).
add_library(sloshkit_run STATIC
  src/case_simulation.cpp
  src/case_controller.cpp
  src/model_file.cpp
  src/narx_plant.cpp
  src/checkpoint_file.cpp
  src/record_streams.cpp
  src/run_observers.cpp
)
target_link_libraries(sloshkit_run PUBLIC sloshkit_cli_ops sloshkit::coupling sloshkit::case_file
  sloshkit::identify PRIVATE tomlplusplus::tomlplusplus sloshkit_warnings)
target_link_libraries(slosh PRIVATE sloshkit_run)

# The identification campaign: plan, cases, batch, fits and report (a library for the tests).
add_library(sloshkit_campaign STATIC
  src/cmd_campaign.cpp
  src/campaign/plan.cpp
  src/campaign/model_scores.cpp
  src/campaign/model_steppers.cpp
  src/campaign/coupled_run.cpp
  src/campaign/report.cpp
  src/campaign/campaign.cpp
)
target_link_libraries(sloshkit_campaign PUBLIC sloshkit_cli_ops sloshkit::identify
  PRIVATE sloshkit_run tomlplusplus::tomlplusplus sloshkit_warnings)
target_link_libraries(slosh PRIVATE sloshkit_campaign)
add_dependencies(slosh sloshkit_git_version)
add_dependencies(sloshkit_cli_ops sloshkit_git_version)
