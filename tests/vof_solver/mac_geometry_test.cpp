// The precomputed face and wall geometry of the MAC grid against its definitions, face by face and
// cell by cell, on a cut cylinder (cut cells, closed cells, faces on the grid boundary).
//   open_neighbours: bit 2d (2d + 1) of face f normal to e is set iff the next face normal to e
//     along -d (+d) lies inside the face array and is open (mac_geometry.hpp).
//   WallCells: exactly the open cells whose wall area vector or carried volume is non-zero, in
//     (k, j, i) order, grouped by slab (wall_loads.hpp).

#include "mac_geometry.hpp"
#include "ns_test_grids.hpp"
#include "wall_loads.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace sloshkit::vof {
namespace {

TEST(MacGeometry, OpenNeighbourBitsMatchTheBoundsAndOpenTest) {
  const mesher::CutCellGrid grid = test::make_upright_cylinder_grid(0.045, 0.07, 6);
  const detail::MacGeometry mac = detail::make_mac_geometry(grid);
  long mismatches = 0;
  long set_bits = 0;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const Eigen::Vector3i n = grid.face_extent(e);
    ASSERT_EQ(mac.open_neighbours[ue].size(), grid.face_count(e));
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const std::size_t f = grid.face_index(e, i, j, k);
          for (int d = 0; d < 3; ++d) {
            for (const int side : {-1, 1}) {
              Eigen::Vector3i q(i, j, k);
              q[d] += side;
              const bool inside = (q.array() >= 0).all() && (q.array() < n.array()).all();
              const bool expected =
                  inside && mac.open[ue][grid.face_index(e, q.x(), q.y(), q.z())] != 0;
              const unsigned bit = 1U << (2 * d + (side > 0 ? 1 : 0));
              const bool stored = (mac.open_neighbours[ue][f] & bit) != 0;
              mismatches += expected != stored ? 1 : 0;
              set_bits += stored ? 1 : 0;
            }
          }
        }
      }
    }
  }
  std::printf("open-neighbour bits: %ld set, %ld differ from the definition (tolerance 0)\n",
              set_bits, mismatches);
  EXPECT_GT(set_bits, 0);
  EXPECT_EQ(mismatches, 0);
}

TEST(MacGeometry, WallCellsAreTheOpenCellsWithAWallPart) {
  const mesher::CutCellGrid grid = test::make_upright_cylinder_grid(0.045, 0.07, 6);
  const detail::WallCells walls = detail::find_wall_cells(grid);
  ASSERT_EQ(walls.slab_begin.size(), static_cast<std::size_t>(grid.cells.z()) + 1);
  const double h = grid.spacing;
  std::size_t next = 0;
  long wrong = 0;
  for (int k = 0; k < grid.cells.z(); ++k) {
    EXPECT_EQ(walls.slab_begin[static_cast<std::size_t>(k)], next);
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        const double open = grid.open_volume_fraction[c];
        if (!(open > 0.0)) {
          continue;
        }
        bool has_wall = false;
        for (int d = 0; d < 3; ++d) {
          const auto ud = static_cast<std::size_t>(d);
          Eigen::Vector3i up(i, j, k);
          up[d] += 1;
          const double lower = grid.open_area_fraction[ud][grid.face_index(d, i, j, k)];
          const double upper =
              grid.open_area_fraction[ud][grid.face_index(d, up.x(), up.y(), up.z())];
          has_wall = has_wall || upper != lower ||
                     open * grid.cell_volume() - 0.5 * h * h * h * (lower + upper) != 0.0;
        }
        if (!has_wall) {
          continue;
        }
        if (next >= walls.cells.size() || walls.cells[next].cell != c) {
          ++wrong;
        } else {
          ++next;
        }
      }
    }
  }
  std::printf("wall cells: %zu listed, %zu expected in order, %ld missing or out of order "
              "(tolerance 0)\n",
              walls.cells.size(), next, wrong);
  EXPECT_GT(walls.cells.size(), 0U);
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(next, walls.cells.size());
  EXPECT_EQ(walls.slab_begin.back(), walls.cells.size());
}

} // namespace
} // namespace sloshkit::vof
