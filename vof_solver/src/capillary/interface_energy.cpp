// Capillary free energy sigma (A_lg - cos(theta) A_wet) of a state (de Gennes, Brochard-Wyart &
// Quere 2004, ch. 1); the discrete areas are described in interface_energy.hpp.

#include "sloshkit/vof_solver/interface_energy.hpp"

#include "cut_cell_geometry.hpp"

#include "sloshkit/vof_solver/contact_angle.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace sloshkit::vof {
namespace {

double polygon_area(const std::vector<Eigen::Vector3d>& polygon) {
  double area = 0.0;
  for (std::size_t t = 1; t + 1 < polygon.size(); ++t) {
    area += 0.5 * (polygon[t] - polygon[0]).cross(polygon[t + 1] - polygon[0]).norm();
  }
  return area;
}

} // namespace

InterfaceEnergy interface_energy(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                                 double surface_tension, double contact_angle) {
  if (c.size() != grid.cell_count()) {
    throw std::invalid_argument("interface_energy: c must have one value per grid cell");
  }
  if (!(surface_tension >= 0.0) || !(contact_angle >= 0.0 && contact_angle <= M_PI)) {
    throw std::invalid_argument("interface_energy: surface_tension must be >= 0 N/m and "
                                "contact_angle in [0, pi] rad");
  }
  const std::vector<InterfacePlane> planes = reconstruct_interface(grid, c, contact_angle);
  const double face_area = grid.spacing * grid.spacing;
  InterfaceEnergy out;
  // Serial, in cell order: the sums are the same bits with any thread count.
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        if (!(grid.open_volume_fraction[n] > 0.0)) {
          continue;
        }
        const InterfacePlane& plane = planes[n];
        const bool interfacial = plane.normal.lpNorm<1>() > 0.0;
        const bool cut = grid.wall_area[n] > 0.0;
        Eigen::Vector3d wall_normal = Eigen::Vector3d::Zero();
        double wall_offset = 0.0;
        if (cut) {
          const Eigen::Vector3d lower = grid.origin + grid.spacing * Eigen::Vector3d(i, j, k);
          wall_normal = grid.wall_normal[n].normalized();
          wall_offset = wall_normal.dot((grid.wall_centroid[n] - lower) / grid.spacing);
        }
        if (interfacial) {
          std::vector<Eigen::Vector3d> polygon = plane_polygon(plane);
          if (cut) {
            polygon = detail::clipped_by_plane(polygon, wall_normal, wall_offset);
          }
          out.interface_area += polygon_area(polygon) * face_area;
        }
        // Cut-wall patch.
        if (cut) {
          double wet = c[n];
          if (interfacial) {
            const std::vector<Eigen::Vector3d> patch = plane_polygon(
                {wall_normal / wall_normal.lpNorm<1>(), wall_offset / wall_normal.lpNorm<1>()});
            const double whole = polygon_area(patch);
            if (whole > 0.0) {
              const Eigen::Vector3d unit = plane.normal.normalized();
              wet = polygon_area(
                        detail::clipped_by_plane(patch, unit, plane.alpha / plane.normal.norm())) /
                    whole;
            }
          }
          out.total_wall_area += grid.wall_area[n];
          out.wetted_wall_area += wet * grid.wall_area[n];
        }
        // Faces towards closed cells or the domain boundary.
        for (int d = 0; d < 3; ++d) {
          for (const int side : {0, 1}) {
            Eigen::Vector3i neighbour(i, j, k);
            neighbour[d] += side == 0 ? -1 : 1;
            if (detail::open_cell(grid, neighbour)) {
              continue;
            }
            Eigen::Vector3i face(i, j, k);
            face[d] += side;
            const double aperture =
                grid.open_area_fraction[static_cast<std::size_t>(d)]
                                       [grid.face_index(d, face.x(), face.y(), face.z())];
            if (!(aperture > 0.0)) {
              continue;
            }
            double wet = c[n];
            if (interfacial) {
              Eigen::Vector3d slab_lower = Eigen::Vector3d::Zero();
              Eigen::Vector3d slab_size = Eigen::Vector3d::Ones();
              constexpr double thickness = 1e-6;
              slab_lower[d] = side == 0 ? 0.0 : 1.0 - thickness;
              slab_size[d] = thickness;
              wet = box_liquid_fraction(plane, slab_lower, slab_size);
            }
            out.total_wall_area += aperture * face_area;
            out.wetted_wall_area += wet * aperture * face_area;
          }
        }
      }
    }
  }
  out.surface_energy =
      surface_tension * (out.interface_area - std::cos(contact_angle) * out.wetted_wall_area);
  return out;
}

} // namespace sloshkit::vof
