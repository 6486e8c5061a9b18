# vof_solver: two-phase incompressible flow with geometric VOF on the cut-cell grid.
# SuiteSparse stays private to this library (CHOLMOD is the direct Poisson alternative).
# src/ is in folders by concern; the internal headers are included by their bare names from every
# folder (the include directories below), the public ones as sloshkit/vof_solver/NAME.hpp.
set(SLOSHKIT_VOF_SOURCE_FOLDERS
  plic       # PLIC planes, their reconstruction and polygons, the cut-cell geometry
  advection  # split geometric VOF sweeps and the mass-consistent momentum transport
  capillary  # height-function curvature, contact angle, surface-tension force, capillary energy
  momentum   # viscous stress, body acceleration in the rotating frame, the predictor
  poisson    # the pressure Poisson solvers (multigrid-CG, Jacobi-CG, IC-CG, CHOLMOD), projection
  step       # the flow step, its time-step control and its checks
  loads      # wall loads, pad pressures, the fluid's mass properties and momenta
  output     # checkpoint, VTK fields and the PLIC interface as VTK
  shared     # the MAC geometry, thread-count independent sums, parallel copies, timers
)
add_library(sloshkit_vof_solver STATIC
  src/plic/plic_plane.cpp
  src/plic/plic_reconstruction.cpp
  src/plic/plic_polygon.cpp
  src/plic/plic_initialise.cpp
  src/advection/vof_advection.cpp
  src/advection/fluid_advection.cpp
  src/advection/momentum_transport.cpp
  src/capillary/height_function.cpp
  src/capillary/contact_angle.cpp
  src/capillary/surface_tension.cpp
  src/capillary/interface_energy.cpp
  src/momentum/viscous_stress.cpp
  src/momentum/body_acceleration.cpp
  src/momentum/face_accelerations.cpp
  src/poisson/multigrid.cpp
  src/poisson/multigrid_level.cpp
  src/poisson/pressure_poisson.cpp
  src/poisson/pressure_poisson_cg.cpp
  src/poisson/pressure_poisson_sparse.cpp
  src/poisson/projection.cpp
  src/step/flow_solver.cpp
  src/step/time_step_control.cpp
  src/step/step_diagnostics.cpp
  src/loads/wall_loads.cpp
  src/loads/pad_pressures.cpp
  src/loads/fluid_mass.cpp
  src/loads/fluid_momenta.cpp
  src/output/checkpoint.cpp
  src/output/vtk_output.cpp
  src/output/interface_vtk.cpp
  src/shared/mac_geometry.cpp
)
add_library(sloshkit::vof_solver ALIAS sloshkit_vof_solver)
target_include_directories(sloshkit_vof_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The internal headers' folders, also for the white-box tests.
add_library(sloshkit_vof_solver_internal INTERFACE)
list(TRANSFORM SLOSHKIT_VOF_SOURCE_FOLDERS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/
  OUTPUT_VARIABLE internal_include_dirs)
target_include_directories(sloshkit_vof_solver_internal INTERFACE ${internal_include_dirs})
target_link_libraries(sloshkit_vof_solver PUBLIC sloshkit::mesher Eigen3::Eigen
  PRIVATE sloshkit_vof_solver_internal OpenMP::OpenMP_CXX SuiteSparse::cholmod sloshkit_warnings)
