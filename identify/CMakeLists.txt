# identify: EMM fits with Ipopt, SINDy and DMD from force and torque histories.
# Ipopt stays private to this library: its public headers expose Eigen and std types only.
add_library(sloshkit_identify
  src/dataset.cpp
  src/differentiation.cpp
  src/dmd_support.cpp
  src/dmd.cpp
  src/hankel_dmdc.cpp
  src/emm_collocation.cpp
  src/emm_fit.cpp
  src/emm_model_file.cpp
  src/ipopt_support.cpp
  src/feature_library.cpp
  src/low_pass.cpp
  src/narx.cpp
  src/narx_model_file.cpp
  src/narx_regressors.cpp
  src/neural_narx.cpp
  src/neural_narx_model_file.cpp
  src/lbfgs.cpp
  src/nonlinear_emm.cpp
  src/nonlinear_emm_fit.cpp
  src/nonlinear_emm_model_file.cpp
  src/scoring.cpp
  src/sindy.cpp
  src/sparse_regression.cpp
  src/spectrum.cpp
)
add_library(sloshkit::identify ALIAS sloshkit_identify)
target_include_directories(sloshkit_identify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sloshkit_identify PUBLIC Eigen3::Eigen sloshkit::table PRIVATE PkgConfig::IPOPT sloshkit_warnings)
