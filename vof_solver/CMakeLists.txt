# vof_solver: two-phase incompressible flow with geometric VOF on the cut-cell grid.
# SuiteSparse stays private to this library (CHOLMOD is the direct Poisson alternative).
add_library(sloshkit_vof_solver STATIC
  # geometric VOF: PLIC, split advection, curvature, interface output
  src/plic_plane.cpp
  src/plic_reconstruction.cpp
  src/plic_polygon.cpp
  src/plic_initialise.cpp
  src/vof_advection.cpp
  src/interface_vtk.cpp
  # pressure projection
  src/multigrid.cpp
  src/multigrid_level.cpp
  src/pressure_poisson.cpp
  src/pressure_poisson_cg.cpp
  src/pressure_poisson_sparse.cpp
  # the Navier-Stokes step
  src/mac_geometry.cpp
  src/momentum_transport.cpp
  src/viscous_stress.cpp
  src/body_acceleration.cpp
  src/wall_loads.cpp
  # surface tension
  src/surface_tension.cpp
  src/contact_angle.cpp
  # the flow step and its phases
  src/flow_solver.cpp
  src/time_step_control.cpp
  src/fluid_advection.cpp
  src/face_accelerations.cpp
  src/projection.cpp
  src/step_diagnostics.cpp
  src/fluid_mass.cpp
  src/fluid_momenta.cpp
  src/interface_energy.cpp
  src/checkpoint.cpp
  src/vtk_output.cpp
  # wall pressure pads
  src/pad_pressures.cpp
  # curvature
  src/height_function.cpp
)
add_library(sloshkit::vof_solver ALIAS sloshkit_vof_solver)
target_include_directories(sloshkit_vof_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sloshkit_vof_solver PUBLIC sloshkit::mesher Eigen3::Eigen
  PRIVATE OpenMP::OpenMP_CXX SuiteSparse::cholmod sloshkit_warnings)
