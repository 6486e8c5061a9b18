# coupling tests: unit (fast API checks) and validation (analytic answers, docs/benchmarks.md section 5
# and docs/equations.md "Frames and equations").
sloshkit_add_test(NAME coupling_unit_test
  SOURCES manoeuvre_test.cpp sensors_test.cpp history_test.cpp checkpoint_test.cpp
  LIBS sloshkit::coupling LABELS unit)
sloshkit_add_test(NAME coupling_wheel_filter_test SOURCES wheel_filter_test.cpp
  LIBS sloshkit::coupling LABELS validation)
sloshkit_add_test(NAME coupling_emm_plant_test SOURCES emm_plant_test.cpp
  LIBS sloshkit::coupling LABELS validation)
sloshkit_add_test(NAME coupling_rigid_body_test SOURCES rigid_body_test.cpp
  LIBS sloshkit::coupling LABELS validation sanitize)
sloshkit_add_test(NAME coupling_closed_loop_test SOURCES closed_loop_test.cpp
  LIBS sloshkit::coupling LABELS validation)
sloshkit_add_test(NAME coupling_spring_mass_test SOURCES spring_mass_test.cpp
  LIBS sloshkit::coupling LABELS validation)

# `slosh run` end to end (needs the slosh binary).
sloshkit_add_test(NAME coupling_slosh_run_test SOURCES slosh_run_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS validation RUNS_SLOSH)

# The CFD plant (vof_solver behind SloshPlant): rigid-body loads, checkpoint, free-floating momentum.
sloshkit_add_test(NAME coupling_cfd_plant_test SOURCES cfd_plant_test.cpp
  LIBS sloshkit::coupling LABELS validation)
target_include_directories(coupling_cfd_plant_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/vof_solver)

# `slosh run` with the CFD plant on cases/spicesat-x-coarse (needs the slosh binary).
sloshkit_add_test(NAME coupling_slosh_run_cfd_test SOURCES slosh_run_cfd_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS validation RUNS_SLOSH)

# Wall pressure pads (vof_solver/pad_pressures.hpp) on the SPICEsat tank under a switched-on a_O.
sloshkit_add_test(NAME coupling_pad_pressure_test SOURCES pad_pressure_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)

# CFD in the loop against analytic answers on zero-g tanks (docs/benchmarks.md 4.3, 4.4): the
# steady-spin force and the box and cylinder slosh frequencies (20 s CPU).
sloshkit_add_test(NAME coupling_cfd_loop_validation_test SOURCES cfd_loop_validation_test.cpp
  LIBS sloshkit::coupling sloshkit::identify LABELS validation)
target_include_directories(coupling_cfd_loop_validation_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/vof_solver)

# The nonlinear EMM plant in the loop against identify's simulation of the same model.
sloshkit_add_test(NAME coupling_nonlinear_emm_plant_test SOURCES nonlinear_emm_plant_test.cpp
  LIBS sloshkit::coupling sloshkit::identify LABELS validation)
