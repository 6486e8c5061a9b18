// Staggered control-volume geometry and masses; see mac_geometry.hpp for the definitions.

#include "mac_geometry.hpp"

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
  for (int d = 0; d < 3; ++d) {
    // One pass that also zeroes the closed faces (no separate fill: this runs four times a step).
    std::vector<double>& out = face_mass[static_cast<std::size_t>(d)];
    out.resize(grid.face_count(d));
    for_each_face(
        grid, mac, d,
        [&](const OpenFace& face) {
          out[face.index] = 0.5 * (cell_mass[face.left] + cell_mass[face.right]);
        },
        [&](std::size_t f) { out[f] = 0.0; });
  }
}

} // namespace sloshkit::vof::detail
