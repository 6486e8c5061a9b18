sloshkit_add_test(NAME mesher_box_grid_test SOURCES box_grid_test.cpp LIBS sloshkit::mesher LABELS unit)
sloshkit_add_test(NAME mesher_tank_test SOURCES tank_test.cpp LIBS sloshkit::mesher LABELS unit)
sloshkit_add_test(NAME mesher_cut_cell_test SOURCES cut_cell_test.cpp
  LIBS sloshkit::mesher OpenMP::OpenMP_CXX LABELS validation)
sloshkit_add_test(NAME mesher_fill_test SOURCES fill_test.cpp LIBS sloshkit::mesher
  LABELS validation sanitize)
sloshkit_add_test(NAME mesher_surface_mesh_test SOURCES surface_mesh_test.cpp LIBS sloshkit::mesher LABELS validation)
sloshkit_add_test(NAME mesher_vtk_output_test SOURCES vtk_output_test.cpp LIBS sloshkit::mesher LABELS unit)
sloshkit_add_test(NAME mesher_cut_cell_convergence_long_test
  SOURCES cut_cell_convergence_long_test.cpp LIBS sloshkit::mesher OpenMP::OpenMP_CXX LABELS long)
# TIMEOUT: an unbounded adaptive quadrature runs for hours; the suite takes milliseconds.
sloshkit_add_test(NAME mesher_section_geometry_test SOURCES section_geometry_test.cpp
  LIBS sloshkit::mesher LABELS unit TIMEOUT 60)
target_include_directories(mesher_section_geometry_test PRIVATE ${PROJECT_SOURCE_DIR}/mesher/src)
