# geometric VOF
sloshkit_add_test(NAME plic_plane_test SOURCES plic_plane_test.cpp LIBS sloshkit::vof_solver LABELS unit)
sloshkit_add_test(NAME vof_deformation_test SOURCES vof_deformation_test.cpp LIBS sloshkit::vof_solver
  LABELS validation)
sloshkit_add_test(NAME vof_translation_rotation_test SOURCES vof_translation_rotation_test.cpp
  LIBS sloshkit::vof_solver OpenMP::OpenMP_CXX LABELS validation)
sloshkit_add_test(NAME vof_cut_cell_test SOURCES vof_cut_cell_test.cpp LIBS sloshkit::vof_solver
  LABELS validation)
sloshkit_add_test(NAME vof_deformation_long_test SOURCES vof_deformation_long_test.cpp
  LIBS sloshkit::vof_solver LABELS long TIMEOUT 3000)
# Navier-Stokes step
sloshkit_add_test(NAME ns_hydrostatic_test SOURCES ns_hydrostatic_test.cpp LIBS sloshkit::vof_solver
  LABELS validation)
sloshkit_add_test(NAME ns_time_step_test SOURCES ns_time_step_test.cpp LIBS sloshkit::vof_solver
  LABELS unit)
sloshkit_add_test(NAME mac_geometry_test SOURCES mac_geometry_test.cpp LIBS sloshkit::vof_solver
  LABELS unit)
target_link_libraries(mac_geometry_test PRIVATE sloshkit_vof_solver_internal OpenMP::OpenMP_CXX)
sloshkit_add_test(NAME ns_viscous_stability_test SOURCES ns_viscous_stability_test.cpp
  LIBS sloshkit::vof_solver LABELS unit)
target_link_libraries(ns_viscous_stability_test PRIVATE sloshkit_vof_solver_internal
  OpenMP::OpenMP_CXX)
sloshkit_add_test(NAME ns_slosh_test SOURCES ns_slosh_test.cpp LIBS sloshkit::vof_solver
  LABELS validation)
sloshkit_add_test(NAME ns_conservation_test SOURCES ns_conservation_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
# vof_solver tests.
# Pressure Poisson solver (docs/pressure_poisson.md).
sloshkit_add_test(NAME poisson_box_test SOURCES poisson_box_test.cpp
  LIBS sloshkit::vof_solver LABELS validation sanitize)
sloshkit_add_test(NAME poisson_cut_cell_test SOURCES poisson_cut_cell_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
sloshkit_add_test(NAME poisson_density_ratio_test SOURCES poisson_density_ratio_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
sloshkit_add_test(NAME poisson_solver_error_test SOURCES poisson_solver_error_test.cpp
  LIBS sloshkit::vof_solver LABELS unit)
sloshkit_add_test(NAME poisson_fragmented_gas_test SOURCES poisson_fragmented_gas_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
sloshkit_add_test(NAME poisson_threads_test SOURCES poisson_threads_test.cpp
  LIBS sloshkit::vof_solver OpenMP::OpenMP_CXX LABELS unit)
sloshkit_add_test(NAME ns_restart_threads_test SOURCES ns_restart_threads_test.cpp
  LIBS sloshkit::vof_solver OpenMP::OpenMP_CXX LABELS unit)
sloshkit_add_test(NAME ns_frame_test SOURCES ns_frame_test.cpp LIBS sloshkit::vof_solver
  LABELS validation)
sloshkit_add_test(NAME curvature_sphere_test SOURCES curvature_sphere_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
# Both faces of a thin tilted sheet flat to round-off (columns read from either liquid side).
sloshkit_add_test(NAME curvature_thin_sheet_test SOURCES curvature_thin_sheet_test.cpp
  LIBS sloshkit::vof_solver LABELS unit)
sloshkit_add_test(NAME plic_interface_vtk_test SOURCES plic_interface_vtk_test.cpp
  LIBS sloshkit::vof_solver LABELS unit)
sloshkit_add_test(NAME plic_accuracy_test SOURCES plic_accuracy_test.cpp LIBS sloshkit::vof_solver
  LABELS validation)
sloshkit_add_test(NAME vof_zalesak_test SOURCES vof_zalesak_test.cpp LIBS sloshkit::vof_solver
  LABELS validation)
sloshkit_add_test(NAME poisson_density_ratio_long_test SOURCES poisson_density_ratio_test.cpp
  LIBS sloshkit::vof_solver LABELS long)
target_compile_definitions(poisson_density_ratio_long_test PRIVATE SLOSHKIT_POISSON_LONG)
# surface tension
sloshkit_add_test(NAME st_static_drop_test SOURCES st_static_drop_test.cpp LIBS sloshkit::vof_solver
  OpenMP::OpenMP_CXX LABELS validation)
sloshkit_add_test(NAME st_static_drop_long_test SOURCES st_static_drop_test.cpp
  LIBS sloshkit::vof_solver OpenMP::OpenMP_CXX LABELS long TIMEOUT 3000)
target_compile_definitions(st_static_drop_long_test PRIVATE SLOSHKIT_ST_LONG)
# Rotating frame and loads: the Coriolis step is tested on its own (internal header).
sloshkit_add_test(NAME ns_inertial_oscillation_test SOURCES ns_inertial_oscillation_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
target_link_libraries(ns_inertial_oscillation_test PRIVATE sloshkit_vof_solver_internal OpenMP::OpenMP_CXX)
sloshkit_add_test(NAME ns_solid_body_rotation_test SOURCES ns_solid_body_rotation_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
sloshkit_add_test(NAME ns_loads_balance_test SOURCES ns_loads_balance_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
sloshkit_add_test(NAME st_capillary_wave_test SOURCES st_capillary_wave_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
sloshkit_add_test(NAME st_oscillating_drop_test SOURCES st_oscillating_drop_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
sloshkit_add_test(NAME st_oscillating_drop_long_test SOURCES st_oscillating_drop_test.cpp
  LIBS sloshkit::vof_solver LABELS long TIMEOUT 3000)
target_compile_definitions(st_oscillating_drop_long_test PRIVATE SLOSHKIT_ST_LONG)
sloshkit_add_test(NAME st_capillary_wave_long_test SOURCES st_capillary_wave_test.cpp
  LIBS sloshkit::vof_solver LABELS long TIMEOUT 3000)
target_compile_definitions(st_capillary_wave_long_test PRIVATE SLOSHKIT_ST_LONG)
# Contact angle.
sloshkit_add_test(NAME st_sessile_drop_test SOURCES st_sessile_drop_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
sloshkit_add_test(NAME st_sessile_drop_long_test SOURCES st_sessile_drop_test.cpp
  LIBS sloshkit::vof_solver LABELS long TIMEOUT 3000)
target_compile_definitions(st_sessile_drop_long_test PRIVATE SLOSHKIT_ST_LONG)
# Wall loads closed by the contact-line pull: a zero-g meniscus at rest.
sloshkit_add_test(NAME ns_contact_line_load_test SOURCES ns_contact_line_load_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
# TIMEOUT per test: the flat start at R/h = 18 takes 8357 steps, 231 s of one core, up to three
# times that beside another test on a loaded 2-core machine.
sloshkit_add_test(NAME st_meniscus_test SOURCES st_meniscus_test.cpp
  LIBS sloshkit::vof_solver LABELS validation TIMEOUT 1500)
# TIMEOUT per test: the flat start at R/h = 24 takes about 15000 steps, 17 min of CPU (from the
# 231 s of R/h = 18), several times that in wall time on a loaded machine.
sloshkit_add_test(NAME st_meniscus_long_test SOURCES st_meniscus_test.cpp
  LIBS sloshkit::vof_solver LABELS long TIMEOUT 20000)
target_compile_definitions(st_meniscus_long_test PRIVATE SLOSHKIT_ST_LONG)
sloshkit_add_test(NAME st_capillary_slosh_test SOURCES st_capillary_slosh_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
sloshkit_add_test(NAME st_capillary_slosh_long_test SOURCES st_capillary_slosh_test.cpp
  LIBS sloshkit::vof_solver LABELS long TIMEOUT 3000)
target_compile_definitions(st_capillary_slosh_long_test PRIVATE SLOSHKIT_ST_LONG)
sloshkit_add_test(NAME st_contact_curvature_test SOURCES st_contact_curvature_test.cpp
  LIBS sloshkit::vof_solver LABELS unit)
sloshkit_add_test(NAME st_contact_spicesat_long_test SOURCES st_contact_spicesat_test.cpp
  LIBS sloshkit::vof_solver LABELS long TIMEOUT 6000)
sloshkit_add_test(NAME st_zero_g_energy_test SOURCES st_zero_g_energy_test.cpp
  LIBS sloshkit::vof_solver LABELS validation)
sloshkit_add_test(NAME st_ninety_degree_cut_wall_test SOURCES st_ninety_degree_cut_wall_test.cpp
  LIBS sloshkit::vof_solver LABELS unit)
sloshkit_add_test(NAME st_cut_wall_curvature_test SOURCES st_cut_wall_curvature_test.cpp
  LIBS sloshkit::vof_solver LABELS unit)

# The fluid's mass properties and momenta (fluid_mass.hpp) against solid boxes and cylinders.
sloshkit_add_test(NAME fluid_mass_test SOURCES fluid_mass_test.cpp LIBS sloshkit::vof_solver
  LABELS unit)
