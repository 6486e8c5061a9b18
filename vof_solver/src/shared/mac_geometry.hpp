#pragma once
// Geometry of the staggered (MAC) momentum control volumes on the cut-cell grid (internal).
//
// The velocity unknown of face f (normal to e, between cells L = R - e_e and R) lives on the
// staggered control volume made of the halves of L and R next to f. Its volume and mass are
//   V_f = (a_v,L + a_v,R) h^3 / 2,   M_f = (m_L + m_R) / 2,   m_c = rho(c_c) a_v,c h^3,
// so the face masses always sum to the cell masses and the face density rho_f = M_f / V_f is the
// one the VOF mass fixes (mass-momentum consistency, Arrufat et al. 2021 JCP 439:110377, sec. 3).
// A face is an unknown ("open") when its aperture is > 0 and both cells exist and are open;
// every other face is wall: its velocity is 0 and its half cells belong to the wall.

#include "deterministic_sum.hpp"

#include "sloshkit/mesher/cut_cell_grid.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace sloshkit::vof::detail {

using FaceArray = std::array<std::vector<double>, 3>;

struct MacGeometry {
  std::array<std::vector<unsigned char>, 3> open; ///< 1 where the face carries a velocity unknown
  FaceArray face_volume;                          ///< V_f, m^3 (0 on wall faces)
  /// Per face normal to e: bit 2d (2d + 1) is set where the next face normal to e along -d (+d)
  /// lies inside the array and is open; the bounds and open tests of a face stencil in one load.
  std::array<std::vector<unsigned char>, 3> open_neighbours;
};

MacGeometry make_mac_geometry(const mesher::CutCellGrid& grid);

/// Cell masses m_c = (rho_g + (rho_l - rho_g) c) a_v h^3, kg.
void compute_cell_masses(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                         double liquid_density, double gas_density, std::vector<double>& mass);

/// Face masses M_f = (m_L + m_R) / 2 on open faces, 0 on wall faces, kg.
void compute_face_masses(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                         const std::vector<double>& cell_mass, FaceArray& face_mass);

/// An open face as for_each_open_face hands it to the visitor: its index in the face array, the
/// indices of the cells below (left) and above (right) it along its normal, its grid position.
struct OpenFace {
  std::size_t index;
  std::size_t left;
  std::size_t right;
  int i;
  int j;
  int k;
};

/// Calls visit(const OpenFace&) for every open face normal to e, in (k, j, i) order, and
/// visit_closed(f) for every other face f normal to e (so an output array needs no fill first).
/// With `in_parallel` the k slabs are shared among the OpenMP threads (static schedule), so `visit`
/// must only write data of its own face (or of its own slab, face.k); without it the faces are
/// visited in order on the calling thread (for order-dependent sums).
template <typename Visit, typename VisitClosed>
void for_each_face(const mesher::CutCellGrid& grid, const MacGeometry& mac, int e, Visit&& visit,
                   VisitClosed&& visit_closed, bool in_parallel = true) {
  const std::vector<unsigned char>& open = mac.open[static_cast<std::size_t>(e)];
  const Eigen::Vector3i n = grid.face_extent(e);
  const auto face_row = static_cast<std::size_t>(n.x());
  const auto face_slab = face_row * static_cast<std::size_t>(n.y());
  const auto cell_row = static_cast<std::size_t>(grid.cells.x());
  const auto cell_slab = cell_row * static_cast<std::size_t>(grid.cells.y());
  // Open faces have both cells inside the grid, so right - step is a valid index there.
  const std::size_t step = e == 0 ? 1 : e == 1 ? cell_row : cell_slab;
#pragma omp parallel for schedule(static) if (in_parallel)
  for (int k = 0; k < n.z(); ++k) {
    for (int j = 0; j < n.y(); ++j) {
      const std::size_t face_start =
          face_row * static_cast<std::size_t>(j) + face_slab * static_cast<std::size_t>(k);
      const std::size_t cell_start =
          cell_row * static_cast<std::size_t>(j) + cell_slab * static_cast<std::size_t>(k);
      for (int i = 0; i < n.x(); ++i) {
        const std::size_t f = face_start + static_cast<std::size_t>(i);
        if (!open[f]) {
          visit_closed(f);
          continue;
        }
        const std::size_t right = cell_start + static_cast<std::size_t>(i);
        visit(OpenFace{f, right - step, right, i, j, k});
      }
    }
  }
}

/// for_each_face without a visitor for the closed faces.
template <typename Visit>
void for_each_open_face(const mesher::CutCellGrid& grid, const MacGeometry& mac, int e,
                        Visit&& visit, bool in_parallel = true) {
  for_each_face(
      grid, mac, e, std::forward<Visit>(visit), [](std::size_t) {}, in_parallel);
}

/// max_f |v_f| over all three components (e.g. the largest face speed), in parallel; a max, so the
/// same with any thread count.
inline double max_abs(const FaceArray& v) {
  double largest = 0.0;
  for (const std::vector<double>& component : v) {
    const auto count = static_cast<std::ptrdiff_t>(component.size());
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (std::ptrdiff_t f = 0; f < count; ++f) {
      largest = std::max(largest, std::abs(component[static_cast<std::size_t>(f)]));
    }
  }
  return largest;
}

/// Centre of face (d, i, j, k), m.
inline Eigen::Vector3d face_centre(const mesher::CutCellGrid& grid, int d, int i, int j, int k) {
  Eigen::Vector3d x = grid.origin + grid.spacing * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
  x[d] -= 0.5 * grid.spacing;
  return x;
}

} // namespace sloshkit::vof::detail
