// The seven SPICEsat reference cases (cases/spicesat-x ... -xyz): each loads
// and validates (load_case: every key against the schema and the cross-key rules; no run), holds
// the SPICEsat reference values (docs/equations.md, "Reference tank": tank, placement, fluid,
// initial state, spacecraft, the bang-stop-bang command, grid, duration), its pads fit the tank (8
// strips of 16 pads on the exact surface), it has a README, and cases/spicesat-reference.txt lists
// all seven for `slosh batch`.
#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/mesher_inputs.hpp"
#include "sloshkit/vof_solver/pad_pressures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace sloshkit::cli;

const fs::path kCases = fs::path(SLOSHKIT_SOURCE_DIR) / "cases";

struct Reference {
  const char* name;
  AxisSet axes;
};

const Reference kReferences[] = {{"x", AxisSet::x},    {"y", AxisSet::y},   {"z", AxisSet::z},
                                 {"xy", AxisSet::xy},  {"xz", AxisSet::xz}, {"yz", AxisSet::yz},
                                 {"xyz", AxisSet::xyz}};

TEST(CliCaseFiles, SpicesatReferenceCasesLoadAndHoldTheIssueValues) {
  for (const Reference& r : kReferences) {
    const fs::path directory = kCases / (std::string("spicesat-") + r.name);
    SCOPED_TRACE(directory.string());
    const Case c = load_case(directory);
    EXPECT_TRUE(fs::is_regular_file(directory / "README.md"));
    EXPECT_DOUBLE_EQ(c.tank.diameter, 0.09);
    EXPECT_DOUBLE_EQ(c.tank.straight_length, 0.1295);
    EXPECT_EQ(c.tank.centre_from_cog, Eigen::Vector3d(0.0, 0.15, 0.0));
    EXPECT_DOUBLE_EQ(c.fluid.liquid_density, 998.0);
    EXPECT_DOUBLE_EQ(c.fluid.contact_angle_deg, 40.0);
    EXPECT_EQ(c.environment.gravity, Eigen::Vector3d::Zero());
    EXPECT_DOUBLE_EQ(c.grid.cell_size, 0.003);
    EXPECT_DOUBLE_EQ(c.initial.fill_ratio.value_or(0.0), 0.70);
    EXPECT_EQ(c.initial.state, InitialState::both_ends);
    EXPECT_EQ(c.spacecraft.inertia, Eigen::Matrix3d(0.058 * Eigen::Matrix3d::Identity()));
    EXPECT_TRUE(c.spacecraft.inertia_includes_liquid);
    EXPECT_EQ(c.spacecraft.wheel_model, WheelModel::filtered);
    EXPECT_EQ(c.excitation.kind, ExcitationKind::bang_stop_bang);
    EXPECT_EQ(c.excitation.axes, r.axes);
    EXPECT_DOUBLE_EQ(c.excitation.torque, 0.006);
    EXPECT_DOUBLE_EQ(c.excitation.start, 30.0);
    EXPECT_DOUBLE_EQ(c.excitation.t_dur.value_or(0.0), 6.0);
    EXPECT_DOUBLE_EQ(c.excitation.t_dwell.value_or(0.0), 10.0);
    EXPECT_EQ(c.plant.kind, PlantKind::cfd);
    EXPECT_DOUBLE_EQ(c.run.duration, 100.0);

    const sloshkit::mesher::Tank tank = make_tank(c);
    sloshkit::vof::PadLayout layout;
    layout.pads_per_strip = c.pads.pads_per_strip;
    layout.size = c.pads.size;
    layout.wall_strips = c.pads.wall_strips;
    layout.wall_axial_start = c.pads.wall_axial_start;
    layout.wall_pitch = c.pads.wall_pitch;
    layout.cap_strips = c.pads.cap_strips;
    layout.cap_pitch = c.pads.cap_pitch;
    EXPECT_EQ(sloshkit::vof::make_pad_layout(tank, layout).size(), 128U);
  }
  std::printf("7 SPICEsat reference cases loaded and validated, 128 pads each\n");
}

TEST(CliCaseFiles, ReferenceListNamesTheSevenCases) {
  std::ifstream in(kCases / "spicesat-reference.txt");
  ASSERT_TRUE(in) << "cases/spicesat-reference.txt is missing";
  std::set<std::string> listed;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) {
      listed.insert(line);
      EXPECT_TRUE(fs::is_regular_file(fs::path(SLOSHKIT_SOURCE_DIR) / line / "case.toml")) << line;
    }
  }
  std::set<std::string> expected;
  for (const Reference& r : kReferences) {
    expected.insert(std::string("cases/spicesat-") + r.name);
  }
  EXPECT_EQ(listed, expected);
}

} // namespace
