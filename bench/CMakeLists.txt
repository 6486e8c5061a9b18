# Benchmarks: never part of a test suite. Each target prints cells x steps per second and a
# per-phase time split; see the README section "Benchmarks".

# Pressure Poisson solvers on the SPICEsat tank (3 mm and 1.5 mm): the table in docs/pressure_poisson.md.
add_executable(poisson_bench poisson_bench.cpp)
target_include_directories(poisson_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/vof_solver)
target_link_libraries(poisson_bench PRIVATE sloshkit::vof_solver OpenMP::OpenMP_CXX sloshkit_warnings)

# The two-phase flow step on the SPICEsat tank (3 mm and 1.5 mm): docs/vof_solver.md.
add_executable(vof_step_bench vof_step_bench.cpp)
target_link_libraries(vof_step_bench PRIVATE sloshkit::vof_solver OpenMP::OpenMP_CXX sloshkit_warnings)

# Geometric VOF advection (PLIC, split sweeps) on the standard advection tests: docs/vof_advection.md.
add_executable(vof_advection_bench vof_advection_bench.cpp)
target_link_libraries(vof_advection_bench PRIVATE sloshkit::vof_solver OpenMP::OpenMP_CXX sloshkit_warnings)

# Which cells set the advective time-step limit on the SPICEsat tank: docs/vof_solver.md.
add_executable(vof_step_bench_limits vof_step_bench_limits.cpp)
target_link_libraries(vof_step_bench_limits PRIVATE sloshkit::vof_solver sloshkit_warnings)

# Identification fit times on 4 histories of 10^4 samples (EMM, SINDy, DMD): docs/identify.md.
add_executable(identify_fit_bench identify_fit_bench.cpp)
target_include_directories(identify_fit_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/identify)
target_link_libraries(identify_fit_bench PRIVATE sloshkit::identify sloshkit_warnings)

# The grid-convergence table of the CFD slosh loads (bench/grid_convergence.sh): docs/grid_convergence.md.
add_executable(grid_convergence_table grid_convergence_table.cpp)
target_link_libraries(grid_convergence_table PRIVATE sloshkit::identify nlohmann_json::nlohmann_json sloshkit_warnings)

# The two load estimates of a CFD run compared (history.csv against wall_loads.csv): docs/coupling.md.
add_executable(load_closure load_closure.cpp)
target_link_libraries(load_closure PRIVATE sloshkit::identify sloshkit_warnings)
