// Balanced-force capillary acceleration sigma kappa_f (grad c)_f / rho_f on the MAC faces
// (Francois et al. 2006, JCP 213:141, eq. 17-19; Popinet 2009, JCP 228:5838, sec. 2.2); see
// surface_tension.hpp.

#include "surface_tension.hpp"

namespace sloshkit::vof::detail {

namespace {

// Face curvature: the mean over the adjacent cells that have a curvature. Averaging only
// interfacial cells keeps kappa_f from being halved next to a full or empty cell (Popinet 2009,
// sec. 2.2).
double face_curvature(const CurvatureField& field, std::size_t left, std::size_t right) {
  const bool has_left = field.method[left] != CurvatureMethod::none;
  const bool has_right = field.method[right] != CurvatureMethod::none;
  if (has_left && has_right) {
    return 0.5 * (field.curvature[left] + field.curvature[right]);
  }
  if (has_left) {
    return field.curvature[left];
  }
  if (has_right) {
    return field.curvature[right];
  }
  return 0.0;
}

} // namespace

void compute_surface_tension_acceleration(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                          const std::vector<double>& c,
                                          const CurvatureField& curvature, double surface_tension,
                                          const FaceArray& beta, FaceArray& acceleration) {
  const double sigma_over_h = surface_tension / grid.spacing;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    acceleration[ue].assign(grid.face_count(e), 0.0);
    const Eigen::Vector3i n = grid.face_extent(e);
    const Eigen::Vector3i step = Eigen::Vector3i::Unit(e);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const std::size_t f = grid.face_index(e, i, j, k);
          if (!mac.open[ue][f]) {
            continue;
          }
          const std::size_t left = grid.cell_index(i - step.x(), j - step.y(), k - step.z());
          const std::size_t right = grid.cell_index(i, j, k);
          const double jump = c[right] - c[left];
          if (jump == 0.0) {
            continue;
          }
          acceleration[ue][f] =
              sigma_over_h * face_curvature(curvature, left, right) * jump * beta[ue][f];
        }
      }
    }
  }
}

} // namespace sloshkit::vof::detail
