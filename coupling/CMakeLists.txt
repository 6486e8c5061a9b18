# coupling: spacecraft rigid body, reaction wheels, manoeuvres, controllers, sensors, slosh plants
# (EMM, spring-mass; the CFD plant adapts vof_solver) and the coupled stepping loop.
add_library(sloshkit_coupling
  src/second_order_lti.cpp
  src/reaction_wheels.cpp
  src/rigid_body.cpp
  src/slosh_plant.cpp
  src/emm_plant.cpp
  src/nonlinear_emm_plant.cpp
  src/spring_mass_plant.cpp
  src/cfd_plant.cpp
  src/manoeuvre.cpp
  src/prescribed_motion.cpp
  src/controller.cpp
  src/sensors.cpp
  src/coupled_simulation.cpp
  src/checkpoint_io.cpp
)
add_library(sloshkit::coupling ALIAS sloshkit_coupling)
target_include_directories(sloshkit_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sloshkit_coupling PUBLIC sloshkit::vof_solver sloshkit::table Eigen3::Eigen
  PRIVATE sloshkit_warnings)
