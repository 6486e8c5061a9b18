// Static contact angle: n . n_w = -cos(theta) imposed on the interface normal of the contact cells
// by the rotation n_theta = -cos(theta) n_w + sin(theta) t / |t|, t = n - (n . n_w) n_w (Afkhami &
// Bussmann 2008, Int. J. Numer. Meth. Fluids 57:453, sec. 3; on embedded walls Tavares et al. 2024
// and Basilisk src/contact-embed.h). The contact planes, extended through the wall, are the ghost
// volume fractions and ghost heights of the height-function curvature; see contact_angle.hpp and
// docs/contact_angle.md.

#include "sloshkit/vof_solver/contact_angle.hpp"

#include "cut_cell_geometry.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace sloshkit::vof {
namespace {

struct Wall {
  Eigen::Vector3d normal; ///< unit, out of the fluid
  Eigen::Vector3d point;  ///< a point of the wall plane, cell-local coordinates
};

std::optional<Wall> cell_wall(const mesher::CutCellGrid& grid, int i, int j, int k) {
  const std::size_t n = grid.cell_index(i, j, k);
  if (grid.wall_area[n] > 0.0) {
    const Eigen::Vector3d lower = grid.origin + grid.spacing * Eigen::Vector3d(i, j, k);
    return Wall{grid.wall_normal[n].normalized(), (grid.wall_centroid[n] - lower) / grid.spacing};
  }
  // Uncut cell: walls on its faces (closed neighbours, closed faces, the domain boundary).
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  for (int d = 0; d < 3; ++d) {
    for (const int side : {-1, 1}) {
      Eigen::Vector3i p(i, j, k);
      p[d] += side;
      Eigen::Vector3i face(i, j, k);
      face[d] += side > 0 ? 1 : 0;
      const bool closed_face =
          !detail::open_cell(grid, p) ||
          !(grid.open_area_fraction[static_cast<std::size_t>(d)]
                                   [grid.face_index(d, face.x(), face.y(), face.z())] > 0.0);
      if (closed_face) {
        direction[d] += side;
      }
    }
  }
  if (direction.squaredNorm() == 0.0) {
    return std::nullopt;
  }
  // The face centre (one wall), edge midpoint (two) or corner (three) the walls meet at.
  return Wall{direction.normalized(),
              Eigen::Vector3d::Constant(0.5) + 0.5 * direction.cwiseSign().cast<double>()};
}

} // namespace

std::optional<Eigen::Vector3d> cell_wall_normal(const mesher::CutCellGrid& grid, int i, int j,
                                                int k) {
  const std::optional<Wall> wall = cell_wall(grid, i, j, k);
  if (!wall) {
    return std::nullopt;
  }
  return wall->normal;
}

Eigen::Vector3d impose_contact_angle(const Eigen::Vector3d& normal,
                                     const Eigen::Vector3d& wall_normal, double contact_angle) {
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d tangential = n - n.dot(wall_normal) * wall_normal;
  if (tangential.norm() < 1e-9) {
    return normal / normal.lpNorm<1>();
  }
  const Eigen::Vector3d rotated =
      -std::cos(contact_angle) * wall_normal + std::sin(contact_angle) * tangential.normalized();
  return rotated / rotated.lpNorm<1>();
}

ContactCells find_contact_cells(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                                double contact_angle) {
  if (!(contact_angle >= 0.0 && contact_angle <= 3.14159265358979323846)) {
    throw std::invalid_argument("contact angle must lie in [0, pi] rad (measured in the liquid)");
  }
  if (c.size() != grid.cell_count()) {
    throw std::invalid_argument("find_contact_cells: c must have one value per grid cell");
  }
  ContactCells out;
  out.plane_index.assign(grid.cell_count(), -1);
  // Serial: contact cells are a 2-D set along the contact line, and the order of `planes` then
  // does not depend on the thread count.
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        if (!(grid.open_volume_fraction[n] > 0.0) || c[n] <= interface_tolerance ||
            c[n] >= 1.0 - interface_tolerance) {
          continue;
        }
        const std::optional<Wall> wall = cell_wall(grid, i, j, k);
        if (!wall) {
          continue;
        }
        const InterfacePlane plane = reconstruct_plane(gather_stencil(grid, c, i, j, k));
        // Does the interface reach the wall? Signs of the plane function at the cube corners
        // projected on the wall plane.
        bool below = false, above = false;
        for (int corner = 0; corner < 8; ++corner) {
          const Eigen::Vector3d xi(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
          const Eigen::Vector3d on_wall = xi - (xi - wall->point).dot(wall->normal) * wall->normal;
          const double phi = plane.normal.dot(on_wall) - plane.alpha;
          below = below || phi < 0.0;
          above = above || phi > 0.0;
        }
        if (!(below && above)) {
          continue;
        }
        InterfacePlane contact;
        contact.normal = impose_contact_angle(plane.normal, wall->normal, contact_angle);
        contact.alpha = plane_alpha(contact.normal, c[n]);
        out.plane_index[n] = static_cast<std::int32_t>(out.planes.size());
        out.planes.push_back(contact);
        out.wall_normals.push_back(wall->normal);
        out.wall_points.push_back(wall->point);
      }
    }
  }
  return out;
}

double ghost_volume_fraction(const InterfacePlane& plane, const Eigen::Vector3i& offset) {
  return box_liquid_fraction(plane, offset.cast<double>(), Eigen::Vector3d::Ones());
}

std::array<double, 2> contact_line_offsets(const ContactCells& contact, std::size_t cell, int d,
                                           double centre_height) {
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 2> out{none, none};
  const std::int32_t p = contact.plane_index[cell];
  if (p < 0) {
    return out;
  }
  const auto index = static_cast<std::size_t>(p);
  const Eigen::Vector3d& n = contact.planes[index].normal;
  const Eigen::Vector3d& wall = contact.wall_normals[index];
  Eigen::Vector3d start = Eigen::Vector3d::Constant(0.5);
  start[d] += centre_height;
  for (int t = 0; t < 2; ++t) {
    const int axis = (d + 1 + t) % 3;
    Eigen::Vector3d along = Eigen::Vector3d::Zero();
    along[axis] = 1.0;
    along[d] = -n[axis] / n[d]; // stays on the contact plane
    const double rate = wall.dot(along);
    if (std::abs(rate) > 1e-6) {
      out[static_cast<std::size_t>(t)] = -wall.dot(start - contact.wall_points[index]) / rate;
    }
  }
  return out;
}

bool extrapolate_ghost_heights(std::array<std::optional<double>, 9>& heights,
                               const std::array<double, 2>& slope,
                               const std::array<double, 2>& offset) {
  auto at = [&](int o1, int o2) -> std::optional<double>& {
    return heights[static_cast<std::size_t>((o1 + 1) + 3 * (o2 + 1))];
  };
  if (!at(0, 0)) {
    return false;
  }
  const double centre = *at(0, 0);
  // Edges: the quadratic g(x) = H(sigma x) through g(-1), g(0) with g'(x_cl) = sigma slope.
  for (int t = 0; t < 2; ++t) {
    for (const int sigma : {-1, 1}) {
      std::optional<double>& ghost = t == 0 ? at(sigma, 0) : at(0, sigma);
      if (ghost) {
        continue;
      }
      const std::optional<double>& opposite = t == 0 ? at(-sigma, 0) : at(0, -sigma);
      const double s = slope[static_cast<std::size_t>(t)];
      const double x_cl = sigma * offset[static_cast<std::size_t>(t)];
      if (opposite && x_cl >= 0.0 && x_cl <= 1.5) {
        const double a = (sigma * s - (centre - *opposite)) / (1.0 + 2.0 * x_cl);
        ghost = 2.0 * centre - *opposite + 2.0 * a;
      } else {
        ghost = centre + s * sigma;
      }
    }
  }
  for (const int o2 : {-1, 1}) {
    for (const int o1 : {-1, 1}) {
      if (at(o1, o2)) {
        continue;
      }
      const int candidates[3][2] = {{o1, 0}, {0, o2}, {0, 0}};
      for (const auto& q : candidates) {
        if (at(q[0], q[1])) {
          at(o1, o2) = *at(q[0], q[1]) + slope[0] * (o1 - q[0]) + slope[1] * (o2 - q[1]);
          break;
        }
      }
    }
  }
  return true;
}

std::vector<InterfacePlane> reconstruct_interface(const mesher::CutCellGrid& grid,
                                                  const std::vector<double>& c,
                                                  double contact_angle) {
  std::vector<InterfacePlane> planes = reconstruct_interface(grid, c);
  const ContactCells contact = find_contact_cells(grid, c, contact_angle);
  for (std::size_t n = 0; n < planes.size(); ++n) {
    if (const InterfacePlane* plane = contact.plane(n)) {
      planes[n] = *plane;
    }
  }
  return planes;
}

} // namespace sloshkit::vof
