#pragma once
// A scratch copy of the coarse SPICEsat CFD case whose out/vtk holds interface snapshots written
// by the solver's own writer (vof::write_interface_vtp) from the case's initial liquid, as
// `slosh run` with output.vtk_interval writes them, without running the flow.

#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/mesher_inputs.hpp"
#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vtk_output.hpp"

#include "support/scratch_dir.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sloshkit::cli::test {

namespace fs = std::filesystem;

inline const fs::path kCoarseCase = fs::path(SLOSHKIT_SOURCE_DIR) / "cases" / "spicesat-x-coarse";

// The scratch case: its grid, tank and initial liquid fraction.
struct SnapshotCase {
  test_support::ScratchDirectory scratch;
  Case the_case = load_case(kCoarseCase);
  mesher::Tank tank = make_tank(the_case);
  mesher::CutCellGrid grid = build_case_grid(the_case, tank);
  std::vector<double> fraction =
      initial_liquid_fraction(initial_liquid(the_case, tank), tank, grid);

  SnapshotCase() {
    fs::create_directories(scratch.path() / "out" / "vtk");
    fs::copy_file(kCoarseCase / "case.toml", scratch.path() / "case.toml");
  }
  /// Snapshots 0..count-1 at t = 0, 0.5, 1, ... s and their interface.pvd.
  void write_snapshots(int count) const {
    std::vector<vof::PvdEntry> entries;
    for (int n = 0; n < count; ++n) {
      const std::string file = "interface_" + std::to_string(n) + ".vtp";
      std::ofstream out(scratch.path() / "out" / "vtk" / file);
      vof::write_interface_vtp(out, grid, fraction);
      entries.push_back({0.5 * n, file});
    }
    std::ofstream pvd(scratch.path() / "out" / "vtk" / "interface.pvd");
    vof::write_pvd(pvd, entries);
  }
};

} // namespace sloshkit::cli::test
