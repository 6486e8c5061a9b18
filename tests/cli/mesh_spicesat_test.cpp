// `slosh mesh cases/spicesat` end to end: the shipped case meshes, the numbers it reports match the
// exact SPICEsat tank geometry (docs/benchmarks.md section 6: head depth 15.240385 mm, volume
// 941 939.952 mm^3, 70 % = 659.358 mL), and every output file is written and readable.

#include "case_test_support.hpp"
#include "sloshkit/cli/case.hpp"
#include "support/expect_relative.hpp"
#include "support/run_slosh.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <string>

namespace {

using namespace sloshkit::cli::testing;
using namespace sloshkit::test_support;
namespace fs = std::filesystem;

TEST(CliSloshMesh, SpicesatCaseMatchesTheExactTank) {
  const ScratchDirectory scratch;
  const fs::path out = scratch.path() / "out";
  const auto start = std::chrono::steady_clock::now();
  const CommandResult result =
      run_slosh({"mesh", source_path("cases/spicesat").string(), "--output", out.string()});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string printed = result.output();
  std::printf("%s(slosh mesh took %.2f s)\n", printed.c_str(), seconds);
  ASSERT_EQ(result.exit_code, 0) << printed;

  for (const char* name :
       {"resolved.toml", "tank.stl", "tank.off", "tank.vtp", "grid.vti", "mesh.json"}) {
    ASSERT_TRUE(fs::is_regular_file(out / name)) << name;
    EXPECT_GT(fs::file_size(out / name), 100u) << name;
  }
  EXPECT_EQ(read_file(out / "tank.stl").rfind("solid", 0), 0u);
  EXPECT_EQ(read_file(out / "tank.off").rfind("OFF", 0), 0u);
  EXPECT_NE(read_file(out / "grid.vti").find("<VTKFile type=\"ImageData\""), std::string::npos);

  const nlohmann::json mesh = nlohmann::json::parse(read_file(out / "mesh.json"));
  const double tank_volume = mesh["tank"]["volume_m3"];
  const double liquid_volume = mesh["liquid"]["volume_m3"];
  expect_relative("tank volume [m^3]", tank_volume, 941939.952e-9, 1e-8);
  expect_relative("head depth [m]", mesh["tank"]["lower_head_depth_m"], 15.240385e-3, 1e-7);
  expect_relative("overall length [m]", mesh["tank"]["overall_length_m"],
                  129.5e-3 + 2 * 15.240385e-3, 1e-7);
  expect_relative("70 % liquid volume [m^3]", liquid_volume, 0.7 * 941939.952e-9, 1e-8);
  expect_relative("liquid mass [kg]", mesh["liquid"]["mass_kg"], 0.7 * 941939.952e-9 * 998.0, 1e-8);
  // Exact cut-cell integration: open volume plus what the tiny-cell policy closed is the tank.
  const double open_volume = mesh["grid"]["open_volume_m3"];
  const double removed = mesh["grid"]["tiny_cell_volume_removed_m3"];
  expect_relative("grid open + closed tiny-cell volume [m^3]", open_volume + removed, tank_volume,
                  1e-9);
  expect_relative("grid open volume [m^3]", open_volume, tank_volume, 1e-4);
  expect_relative("liquid on the grid [m^3]", mesh["liquid"]["volume_on_grid_m3"], liquid_volume,
                  1e-4);
  EXPECT_TRUE(mesh["surface"]["closed"].get<bool>());
  expect_relative("CGAL surface volume at 3 mm edges [m^3]", mesh["surface"]["enclosed_volume_m3"],
                  tank_volume, 2.5e-3);
  EXPECT_GT(mesh["grid"]["cut_cell_count"].get<int>(), 0);
  EXPECT_GE(mesh["program"]["openmp_threads"].get<int>(), 1);

  // resolved.toml reads back as the same case.
  const std::string resolved = read_file(out / "resolved.toml");
  ASSERT_NE(resolved.find("\n[program]\n"), std::string::npos);
  EXPECT_NE(resolved.find("openmp_threads = "), std::string::npos);
  const fs::path again =
      write_case(scratch.path(), "again", resolved.substr(0, resolved.find("\n[program]\n")));
  const sloshkit::cli::Case reread = sloshkit::cli::load_case(again);
  EXPECT_EQ(reread.tank.diameter, 0.09);
  EXPECT_EQ(reread.tank.centre_from_cog, Eigen::Vector3d(0.0, 0.15, 0.0));
  EXPECT_EQ(reread.initial.state, sloshkit::cli::InitialState::both_ends);
  EXPECT_EQ(*reread.excitation.t_dwell, 10.0);
}

} // namespace
