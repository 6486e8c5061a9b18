# sizing: sensor sizing checks (gyro, accelerometer, pressure pads) against the slosh signals in a
# case's histories, and the data budget of an experiment campaign (the SPICEsat paper's sensing suites).
add_library(sloshkit_sizing
  src/sensor_suite.cpp
  src/gyro_noise.cpp
  src/margin.cpp
  src/slosh_signals.cpp
  src/sizing_checks.cpp
  src/data_budget.cpp
)
add_library(sloshkit::sizing ALIAS sloshkit_sizing)
target_include_directories(sloshkit_sizing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sloshkit_sizing PUBLIC Eigen3::Eigen sloshkit::table
  PRIVATE tomlplusplus::tomlplusplus sloshkit_warnings)
