sloshkit_add_test(NAME identify_emm_fit_test SOURCES emm_fit_test.cpp LIBS sloshkit::identify
  LABELS validation)
sloshkit_add_test(NAME identify_sindy_test SOURCES sindy_test.cpp LIBS sloshkit::identify
  LABELS validation sanitize)
sloshkit_add_test(NAME identify_dmd_test SOURCES dmd_test.cpp LIBS sloshkit::identify
  LABELS validation)
sloshkit_add_test(NAME identify_spectrum_test SOURCES spectrum_test.cpp LIBS sloshkit::identify
  LABELS validation)
sloshkit_add_test(NAME identify_low_pass_test SOURCES low_pass_test.cpp LIBS sloshkit::identify
  LABELS unit)
sloshkit_add_test(NAME identify_dataset_test SOURCES dataset_test.cpp LIBS sloshkit::identify
  LABELS unit)
# White-box: the private collocation class behind the EMM fit.
sloshkit_add_test(NAME identify_collocation_test SOURCES collocation_derivatives_test.cpp
  LIBS sloshkit::identify LABELS unit)
target_include_directories(identify_collocation_test PRIVATE ${PROJECT_SOURCE_DIR}/identify/src)
# End to end through the command's own source (the `slosh` binary registers the same function).
sloshkit_add_test(NAME identify_command_test
  SOURCES identify_command_test.cpp ${PROJECT_SOURCE_DIR}/cli/src/cmd_identify.cpp
  LIBS sloshkit::identify sloshkit::case_file sloshkit_cli_ops CLI11::CLI11 LABELS validation
  RUNS_SLOSH)
target_include_directories(identify_command_test PRIVATE ${PROJECT_SOURCE_DIR}/cli/src)
# The SINDy and DMD settings of `slosh identify`, through the binary, against analytic answers.
sloshkit_add_test(NAME identify_options_test SOURCES identify_options_test.cpp
  LIBS sloshkit::identify LABELS validation RUNS_SLOSH)
# Polynomial NARX in free run against an independent RK4 integrator with rate products.
sloshkit_add_test(NAME identify_narx_test SOURCES narx_test.cpp LIBS sloshkit::identify
  LABELS validation)
# The three-axis nonlinear EMM against an independent RK4 integrator of its physics.
sloshkit_add_test(NAME identify_nonlinear_emm_test SOURCES nonlinear_emm_test.cpp
  LIBS sloshkit::identify LABELS validation)
# Hankel DMD with control against linear oscillators of an independent RK4 integrator.
sloshkit_add_test(NAME identify_hankel_dmdc_test SOURCES hankel_dmdc_test.cpp
  LIBS sloshkit::identify LABELS unit)
# Neural NARX in free run against an independent RK4 integrator of a Duffing oscillator; its
# gradient against central differences; bit-identical fits with one and two OpenMP threads.
sloshkit_add_test(NAME identify_neural_narx_test SOURCES neural_narx_test.cpp
  LIBS sloshkit::identify OpenMP::OpenMP_CXX LABELS validation)
# White-box too: the private L-BFGS on the Rosenbrock function.
target_include_directories(identify_neural_narx_test PRIVATE ${PROJECT_SOURCE_DIR}/identify/src)
