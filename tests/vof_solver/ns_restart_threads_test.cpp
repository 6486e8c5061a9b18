// The step is deterministic: 1 and 2 OpenMP threads give bit-identical states (every reduction is
// summed per slab in slab order), and a run restarted from a checkpoint continues bit for bit. Also
// checks that the VTK writers produce well-formed documents with every field.

#include "ns_test_grids.hpp"

#include "sloshkit/vof_solver/checkpoint.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/vtk_output.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

namespace sloshkit::vof {
namespace {

struct Case {
  mesher::CutCellGrid grid = test::make_upright_cylinder_grid(0.045, 0.07, 6);
  FrameMotion frame;
  Case() {
    frame.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
    frame.origin_acceleration = Eigen::Vector3d(3.0, 1.0, 0.0);
    frame.angular_velocity = Eigen::Vector3d(0.0, 0.0, 0.5);
    frame.angular_acceleration = Eigen::Vector3d(0.1, 0.0, 0.2);
  }
  FluidState initial(const FlowSolver& solver) const {
    return solver.make_state(test::liquid_from_level_set(
        grid, [](const Eigen::Vector3d& x) { return x.z() - 0.04 - 0.1 * x.x(); }));
  }
};

bool identical(const FluidState& a, const FluidState& b) {
  bool same = a.volume_fraction == b.volume_fraction && a.pressure == b.pressure &&
              a.time == b.time && a.step_index == b.step_index;
  for (int d = 0; d < 3; ++d) {
    same = same && a.face_velocity[static_cast<std::size_t>(d)] ==
                       b.face_velocity[static_cast<std::size_t>(d)];
  }
  return same;
}

FluidState run(const Case& setup, int threads, int steps, StepReport* last) {
  omp_set_num_threads(threads);
  FlowSolver solver(setup.grid, Fluids{}, test::test_options());
  FluidState state = setup.initial(solver);
  for (int n = 0; n < steps; ++n) {
    *last = solver.step(state, setup.frame, 0.005);
  }
  return state;
}

TEST(NsRestartThreads, OneAndTwoThreadsGiveIdenticalBits) {
  const Case setup;
  StepReport one;
  StepReport two;
  const FluidState a = run(setup, 1, 40, &one);
  const FluidState b = run(setup, 2, 40, &two);
  const bool same = identical(a, b) && one.wall_loads.force == two.wall_loads.force &&
                    one.momentum_balance_force == two.momentum_balance_force;
  std::printf("1 vs 2 threads after 40 steps (max |u| %.3e m/s): bitwise identical measured %s, "
              "required yes\n",
              one.max_velocity, same ? "yes" : "no");
  EXPECT_TRUE(same);
}

TEST(NsRestartThreads, CheckpointRestartIsBitForBit) {
  const Case setup;
  FlowSolver solver(setup.grid, Fluids{}, test::test_options());
  FluidState state = setup.initial(solver);
  for (int n = 0; n < 15; ++n) {
    solver.step(state, setup.frame, 0.005);
  }
  std::stringstream checkpoint;
  write_checkpoint(checkpoint, setup.grid, state);
  for (int n = 0; n < 15; ++n) {
    solver.step(state, setup.frame, 0.005);
  }
  FlowSolver restarted_solver(setup.grid, Fluids{}, test::test_options());
  FluidState restarted = read_checkpoint(checkpoint, setup.grid);
  for (int n = 0; n < 15; ++n) {
    restarted_solver.step(restarted, setup.frame, 0.005);
  }
  const bool same = identical(state, restarted);
  std::printf("restart from a checkpoint at step 15, compared at step 30: bitwise identical "
              "measured %s, required yes\n",
              same ? "yes" : "no");
  EXPECT_TRUE(same);

  std::stringstream wrong_grid;
  write_checkpoint(wrong_grid, mesher::make_box_grid(Eigen::Vector3i(3, 3, 3), 0.01),
                   solver.make_state(std::vector<double>(setup.grid.cell_count(), 0.0)));
  EXPECT_THROW(read_checkpoint(wrong_grid, setup.grid), std::runtime_error);
  std::stringstream truncated(checkpoint.str().substr(0, 100));
  EXPECT_THROW(read_checkpoint(truncated, setup.grid), std::runtime_error);
}

TEST(NsRestartThreads, VtkDocumentsCarryTheFields) {
  const Case setup;
  FlowSolver solver(setup.grid, Fluids{}, test::test_options());
  FluidState state = setup.initial(solver);
  solver.step(state, setup.frame, 0.005);
  std::ostringstream vti;
  write_fields_vti(vti, setup.grid, state);
  const std::string text = vti.str();
  for (const char* name : {"volume_fraction", "pressure", "velocity", "open_volume_fraction"}) {
    EXPECT_NE(text.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
  }
  EXPECT_NE(text.find("</VTKFile>"), std::string::npos);
  std::ostringstream pvd;
  write_pvd(pvd, {{0.0, "fields_0000.vti"}, {0.005, "fields_0001.vti"}});
  EXPECT_NE(pvd.str().find("file=\"fields_0001.vti\""), std::string::npos);
  EXPECT_NE(pvd.str().find("timestep=\"0.005"), std::string::npos);
}

TEST(NsRestartThreads, BadInputIsRejected) {
  const Case setup;
  FlowSolver solver(setup.grid, Fluids{}, test::test_options());
  FluidState state = setup.initial(solver);
  EXPECT_THROW(solver.step(state, setup.frame, 0.0), std::invalid_argument);
  state.pressure.pop_back();
  EXPECT_THROW(solver.step(state, setup.frame, 0.005), std::invalid_argument);
  EXPECT_THROW(solver.make_state(std::vector<double>(3, 0.5)), std::invalid_argument);
  Fluids bad;
  bad.gas_density = 0.0;
  EXPECT_THROW(FlowSolver(setup.grid, bad), std::invalid_argument);
}

// A blow-up is a SolverError naming the first bad value, at the step that produced it.
TEST(NsRestartThreads, BlowUpStopsTheStepWithTheFirstBadValue) {
  const Case setup;
  SolverOptions options = test::test_options();
  options.max_velocity = 1e-3; // the frame's 3 m/s^2 exceeds it within one step
  FlowSolver solver(setup.grid, Fluids{}, options);
  FluidState state = setup.initial(solver);
  try {
    solver.step(state, setup.frame, 0.005);
    ADD_FAILURE() << "a face velocity above max_velocity was accepted";
  } catch (const SolverError& error) {
    std::printf("runaway velocity: %s\n", error.what());
    EXPECT_NE(std::string(error.what()).find("face velocity"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("limit 0.001 m/s"), std::string::npos);
    EXPECT_EQ(error.step_index(), 0);
  }
  EXPECT_EQ(state.step_index, 0) << "the state must stay at the last good step";

  FlowSolver nan_solver(setup.grid, Fluids{}, test::test_options());
  FluidState nan_state = setup.initial(nan_solver);
  nan_solver.step(nan_state, setup.frame, 0.005);
  const std::size_t cell = nan_state.volume_fraction.size() / 2;
  nan_state.volume_fraction[cell] = std::numeric_limits<double>::quiet_NaN();
  try {
    nan_solver.step(nan_state, setup.frame, 0.005);
    ADD_FAILURE() << "a NaN volume fraction was accepted";
  } catch (const SolverError& error) {
    std::printf("NaN volume fraction: %s\n", error.what());
    EXPECT_NE(std::string(error.what()).find("volume fraction nan in cell " + std::to_string(cell)),
              std::string::npos);
    EXPECT_EQ(error.step_index(), 1);
  }
  EXPECT_EQ(nan_state.step_index, 1);
}

// A frame motion gone non-finite (a rigid-body blow-up upstream) is a failure of the computation:
// a SolverError (std::runtime_error, exit status 3 of slosh), never std::invalid_argument (exit
// status 2, bad input). NaN and infinity reach the projection's rhs through the body force.
TEST(NsRestartThreads, ANonFiniteFrameIsASolverErrorNotBadInput) {
  const Case setup;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int which = 0; which < 3; ++which) {
    FrameMotion frame = setup.frame;
    (which == 0   ? frame.origin_acceleration.x()
     : which == 1 ? frame.angular_velocity.z()
                  : frame.angular_acceleration.z()) = which == 1 ? inf : nan;
    FlowSolver solver(setup.grid, Fluids{}, test::test_options());
    FluidState state = setup.initial(solver);
    const FluidState before = state;
    try {
      solver.step(state, frame, 0.005);
      ADD_FAILURE() << "frame " << which << ": a non-finite frame was accepted";
    } catch (const SolverError& error) {
      std::printf("non-finite frame %d: %s\n", which, error.what());
      EXPECT_NE(std::string(error.what()).find("pressure solve failed"), std::string::npos);
    } catch (const std::invalid_argument& error) {
      ADD_FAILURE() << "frame " << which << ": reported as bad input: " << error.what();
    }
    EXPECT_TRUE(identical(state, before)) << "the state must stay at the last good step";
  }
}

} // namespace
} // namespace sloshkit::vof
