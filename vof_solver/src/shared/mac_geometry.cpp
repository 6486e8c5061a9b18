// Staggered control-volume geometry and masses; see mac_geometry.hpp for the definitions.

#include "mac_geometry.hpp"

#include <algorithm>

namespace sloshkit::vof::detail {

MacGeometry make_mac_geometry(const mesher::CutCellGrid& grid) {
  MacGeometry mac;
  const double cell_volume = grid.cell_volume();
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    mac.open[ud].assign(grid.face_count(d), 0);
    mac.face_volume[ud].assign(grid.face_count(d), 0.0);
    const Eigen::Vector3i n = grid.face_extent(d);
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const Eigen::Vector3i right(i, j, k);
          if (right[d] == 0 || right[d] == grid.cells[d]) {
            continue;
          }
          const Eigen::Vector3i left = right - Eigen::Vector3i::Unit(d);
          const std::size_t f = grid.face_index(d, i, j, k);
          const double vl =
              grid.open_volume_fraction[grid.cell_index(left.x(), left.y(), left.z())];
          const double vr = grid.open_volume_fraction[grid.cell_index(i, j, k)];
          if (grid.open_area_fraction[ud][f] > 0.0 && vl > 0.0 && vr > 0.0) {
            mac.open[ud][f] = 1;
            mac.face_volume[ud][f] = 0.5 * (vl + vr) * cell_volume;
          }
        }
      }
    }
  }
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const Eigen::Vector3i n = grid.face_extent(e);
    const std::size_t stride[3] = {1, static_cast<std::size_t>(n.x()),
                                   static_cast<std::size_t>(n.x()) *
                                       static_cast<std::size_t>(n.y())};
    mac.open_neighbours[ue].assign(grid.face_count(e), 0);
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const int coordinate[3] = {i, j, k};
          const std::size_t f = grid.face_index(e, i, j, k);
          unsigned char bits = 0;
          for (int d = 0; d < 3; ++d) {
            if (coordinate[d] > 0 && mac.open[ue][f - stride[d]] != 0) {
              bits |= static_cast<unsigned char>(1U << (2 * d));
            }
            if (coordinate[d] + 1 < n[d] && mac.open[ue][f + stride[d]] != 0) {
              bits |= static_cast<unsigned char>(1U << (2 * d + 1));
            }
          }
          mac.open_neighbours[ue][f] = bits;
        }
      }
    }
  }
  return mac;
}

void compute_cell_masses(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                         double liquid_density, double gas_density, std::vector<double>& mass) {
  const double cell_volume = grid.cell_volume();
  const auto count = static_cast<std::ptrdiff_t>(grid.cell_count());
  mass.resize(grid.cell_count());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t n = 0; n < count; ++n) {
    const auto u = static_cast<std::size_t>(n);
    mass[u] = (gas_density + (liquid_density - gas_density) * c[u]) * grid.open_volume_fraction[u] *
              cell_volume;
  }
}

void compute_face_masses(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                         const std::vector<double>& cell_mass, FaceArray& face_mass) {
  // This runs four times a step: one parallel region for the three directions, and rows of faces
  // without an if per face, which vectorise: open is 0 or 1 and the cell masses are finite and
  // >= 0, so open * mean is the mean or +0. Faces on the box boundary are never open; the others
  // have both cells inside the grid.
  const Eigen::Vector3i& cells = grid.cells;
  const auto cell_row = static_cast<std::size_t>(cells.x());
  const std::size_t cell_slab = cell_row * static_cast<std::size_t>(cells.y());
  for (int d = 0; d < 3; ++d) {
    face_mass[static_cast<std::size_t>(d)].resize(grid.face_count(d));
  }
#pragma omp parallel
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const Eigen::Vector3i n = grid.face_extent(d);
    const auto face_row = static_cast<std::size_t>(n.x());
    const std::size_t face_slab = face_row * static_cast<std::size_t>(n.y());
    const std::size_t step = d == 0 ? 1 : d == 1 ? cell_row : cell_slab;
    const unsigned char* __restrict open = mac.open[ud].data();
    const double* __restrict mass = cell_mass.data();
    double* __restrict out = face_mass[ud].data();
#pragma omp for schedule(static) nowait
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        const std::size_t face_start =
            face_row * static_cast<std::size_t>(j) + face_slab * static_cast<std::size_t>(k);
        const bool boundary_row =
            (d == 1 && (j == 0 || j == cells.y())) || (d == 2 && (k == 0 || k == cells.z()));
        if (boundary_row) {
          std::fill(out + face_start, out + face_start + face_row, 0.0);
          continue;
        }
        // Normal to x, the first and last faces of a row are on the box boundary.
        const int first = d == 0 ? 1 : 0;
        const int end = d == 0 ? cells.x() : n.x();
        if (d == 0) {
          out[face_start] = 0.0;
          out[face_start + face_row - 1] = 0.0;
        }
        const std::size_t cell_start =
            cell_row * static_cast<std::size_t>(j) + cell_slab * static_cast<std::size_t>(k);
        for (int i = first; i < end; ++i) {
          const std::size_t f = face_start + static_cast<std::size_t>(i);
          const std::size_t right = cell_start + static_cast<std::size_t>(i);
          const double mean = 0.5 * (mass[right - step] + mass[right]);
          out[f] = static_cast<double>(open[f]) * mean;
        }
      }
    }
  }
}

} // namespace sloshkit::vof::detail
