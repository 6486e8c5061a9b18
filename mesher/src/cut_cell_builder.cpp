// FAVOR cut-cell grid of a tank from exact cross-section integrals (see cut_cell_builder.hpp).
//
//   open volume   V = int |R ∩ D(rho(s))| ds                  (R: the cell's transverse rectangle)
//   axial face    A = |R ∩ D(rho(s_f))|                       (closed form)
//   side face     A = int |[q0, q1] ∩ [-w, w]| ds,  w = sqrt(rho(s)^2 - p_f^2)
//   wall          dA = rho sqrt(1 + rho'^2) ds dtheta,  n dA = rho (-rho', cos, sin) ds dtheta
//                 -> area, centroid and int n dA from the arc of the circle rho(s) inside R
// Every s-integral is split where rho(s) passes a critical radius of the rectangle (its integrand
// changes form there) and at profile junctions, then integrated by adaptive Gauss-Kronrod to an
// error estimate of 1e-12 of the cell's volume or face area. The closed-surface identity
// int_wall n dA + sum_faces A_f n_f = 0 then holds to that accuracy and is tested.

#include "sloshkit/mesher/cut_cell_builder.hpp"

#include "cell_integrals.hpp"
#include "first_exception.hpp"
#include "profile_sections.hpp"
#include "quadrature.hpp"
#include "section_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sloshkit::mesher {
namespace {

using detail::LocalBox;
using detail::Rectangle;
using Vector7d = Eigen::Matrix<double, 7, 1>;

constexpr double relative_tolerance = 1e-12;
// Values within this of 1 (fractions) or below it (wall area / h^2) are integration round-off of an
// uncut cell or a zero-measure tangency, and are snapped so that uncut cells are exactly uncut.
constexpr double snap = 1e-13;

double snapped_fraction(double fraction) {
  const double clamped = std::clamp(fraction, 0.0, 1.0);
  return clamped > 1.0 - snap ? 1.0 : clamped;
}

struct WallPatch {
  double area = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();      // int x dA in local (s, p, q)
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero(); // int n dA in local (s, p, q)
};

Eigen::Vector3d local_to_body_vector(int axis, const Eigen::Vector3d& local) {
  Eigen::Vector3d body;
  body[axis] = local[0];
  body[(axis + 1) % 3] = local[1];
  body[(axis + 2) % 3] = local[2];
  return body;
}

// Wall patch of the curved (lateral) wall and of flat head plates inside a cell.
WallPatch cell_wall(const Tank& tank, const LocalBox& box, double spacing,
                    std::vector<double>& radii, std::vector<double>& breaks) {
  WallPatch patch;
  const double half = 0.5 * tank.spec().straight_length;
  const double big_r = tank.radius();
  // Flat plates: the plate on a grid plane belongs to the cell on its fluid side.
  const auto add_plate = [&](double s_plate, double sign) {
    const detail::AreaMoments disk = detail::rectangle_disk(box.rect, big_r);
    patch.area += disk.area;
    patch.moment += Eigen::Vector3d(s_plate * disk.area, disk.moment_p, disk.moment_q);
    patch.area_vector[0] += sign * disk.area;
  };
  if (tank.head(TankEnd::lower).kind == HeadKind::flat && box.s0 <= -half && -half < box.s1) {
    add_plate(-half, -1.0);
  }
  if (tank.head(TankEnd::upper).kind == HeadKind::flat && box.s0 < half && half <= box.s1) {
    add_plate(half, 1.0);
  }
  double rho_min = 0.0;
  double rho_max = 0.0;
  if (!detail::profile_radius_range(tank, box.s0, box.s1, rho_min, rho_max) ||
      detail::rectangle_min_distance(box.rect) > rho_max ||
      detail::rectangle_max_distance(box.rect) < rho_min) {
    return patch;
  }
  radii.clear();
  detail::rectangle_critical_radii(box.rect, radii);
  detail::axial_breaks(tank, box.s0, box.s1, radii, breaks);
  // Moments are integrated about the cell centre and scaled by 1/spacing so that every component
  // is an area and one absolute tolerance fits all seven.
  const double sc = 0.5 * (box.s0 + box.s1);
  const double pc = 0.5 * (box.rect.p0 + box.rect.p1);
  const double qc = 0.5 * (box.rect.q0 + box.rect.q1);
  const auto integrand = [&](double s) {
    const double rho = tank.profile_radius(s);
    const detail::ArcMoments arc = detail::circle_in_rectangle(box.rect, rho);
    const double density = detail::profile_area_density(tank, s);
    const double slope = detail::profile_radius_times_slope(tank, s);
    Vector7d value;
    value << density * arc.angle, density * arc.angle * (s - sc) / spacing,
        density * (rho * arc.integral_cos - pc * arc.angle) / spacing,
        density * (rho * arc.integral_sin - qc * arc.angle) / spacing, -slope * arc.angle,
        rho * arc.integral_cos, rho * arc.integral_sin;
    return value;
  };
  const double tolerance = relative_tolerance * spacing * spacing;
  Vector7d sum = Vector7d::Zero();
  for (std::size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
    sum += detail::integrate_smoothed(integrand, breaks[piece], breaks[piece + 1], tolerance,
                                      Vector7d::Zero().eval());
  }
  patch.area += sum[0];
  patch.moment += Eigen::Vector3d(sc * sum[0] + spacing * sum[1], pc * sum[0] + spacing * sum[2],
                                  qc * sum[0] + spacing * sum[3]);
  patch.area_vector += Eigen::Vector3d(sum[4], sum[5], sum[6]);
  return patch;
}

// Open area of a face normal to the tank axis at s_f.
double axial_face_area(const Tank& tank, double s_face, const Rectangle& rect) {
  if (!(s_face > tank.lower_end() && s_face < tank.upper_end())) {
    return 0.0;
  }
  return detail::rectangle_disk(rect, tank.profile_radius(s_face)).area;
}

// Open area of a face along the axis: the plane p = p_face, q in [q0, q1], s in [s0, s1].
double side_face_area(const Tank& tank, double p_face, double q0, double q1, double s0, double s1,
                      double face_area, std::vector<double>& radii, std::vector<double>& breaks) {
  double rho_min = 0.0;
  double rho_max = 0.0;
  if (!detail::profile_radius_range(tank, s0, s1, rho_min, rho_max)) {
    return 0.0;
  }
  const Rectangle line{p_face, p_face, q0, q1};
  if (detail::rectangle_min_distance(line) >= rho_max) {
    return 0.0;
  }
  if (detail::rectangle_max_distance(line) <= rho_min) {
    return face_area;
  }
  radii.assign({std::abs(p_face), std::hypot(p_face, q0), std::hypot(p_face, q1)});
  detail::axial_breaks(tank, s0, s1, radii, breaks);
  const auto chord = [&](double s) {
    const double rho = tank.profile_radius(s);
    const double w = std::sqrt(std::max(0.0, (rho - p_face) * (rho + p_face)));
    return detail::overlap(q0, q1, -w, w);
  };
  const double tolerance = relative_tolerance * face_area;
  double area = 0.0;
  for (std::size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
    area += detail::integrate_smoothed(chord, breaks[piece], breaks[piece + 1], tolerance, 0.0);
  }
  return area;
}

void fill_cells(const Tank& tank, CutCellGrid& grid) {
  const int axis = tank.axis_index();
  const double h = grid.spacing;
  const double cell_volume = grid.cell_volume();
  const int nx = grid.cells.x();
  const int ny = grid.cells.y();
  const int columns = ny * grid.cells.z();
  detail::FirstException failure;
#pragma omp parallel
  {
    std::vector<double> radii;
    std::vector<double> breaks;
#pragma omp for schedule(dynamic, 4)
    for (int column = 0; column < columns; ++column) {
      failure.run([&] {
        const int j = column % ny;
        const int k = column / ny;
        for (int i = 0; i < nx; ++i) {
          const LocalBox box =
              detail::grid_local_box(tank, grid, Eigen::Vector3i(i, j, k), Eigen::Vector3i::Ones());
          const std::size_t c = grid.cell_index(i, j, k);
          const double volume =
              detail::box_tank_volume(tank, box, relative_tolerance * cell_volume, radii, breaks);
          grid.open_volume_fraction[c] = snapped_fraction(volume / cell_volume);
          const WallPatch patch = cell_wall(tank, box, h, radii, breaks);
          if (patch.area > snap * h * h) {
            grid.wall_area[c] = patch.area;
            grid.wall_centroid[c] = tank.to_body(Eigen::Vector3d(patch.moment / patch.area));
            const double norm = patch.area_vector.norm();
            if (norm > 0.0) {
              grid.wall_normal[c] = local_to_body_vector(axis, patch.area_vector / norm);
            }
          }
        }
      });
    }
  }
  failure.rethrow();
}

void fill_faces(const Tank& tank, CutCellGrid& grid, int d) {
  const int axis = tank.axis_index();
  const double h = grid.spacing;
  const double face_area = h * h;
  const Eigen::Vector3i extent = grid.face_extent(d);
  // Face (d, i, j, k): the unit square spanned by the two axes other than d at lower corner
  // (i,j,k).
  const Eigen::Vector3i width = Eigen::Vector3i::Ones() - Eigen::Vector3i::Unit(d);
  const int columns = extent.y() * extent.z();
  std::vector<double>& aperture = grid.open_area_fraction[static_cast<std::size_t>(d)];
  detail::FirstException failure;
#pragma omp parallel
  {
    std::vector<double> radii;
    std::vector<double> breaks;
#pragma omp for schedule(dynamic, 4)
    for (int column = 0; column < columns; ++column) {
      failure.run([&] {
        const int j = column % extent.y();
        const int k = column / extent.y();
        for (int i = 0; i < extent.x(); ++i) {
          const Eigen::Vector3i index(i, j, k);
          double area = 0.0;
          const bool boundary = index[d] == 0 || index[d] == grid.cells[d];
          if (!boundary) {
            const LocalBox box = detail::grid_local_box(tank, grid, index, width);
            if (d == axis) {
              area = axial_face_area(tank, box.s0, box.rect);
            } else if (d == (axis + 1) % 3) {
              area = side_face_area(tank, box.rect.p0, box.rect.q0, box.rect.q1, box.s0, box.s1,
                                    face_area, radii, breaks);
            } else {
              area = side_face_area(tank, box.rect.q0, box.rect.p0, box.rect.p1, box.s0, box.s1,
                                    face_area, radii, breaks);
            }
          }
          aperture[grid.face_index(d, i, j, k)] = snapped_fraction(area / face_area);
        }
      });
    }
  }
  failure.rethrow();
}

} // namespace

CutCellGrid build_cut_cell_grid(const Tank& tank, double spacing, std::size_t max_cells) {
  const double diameter = tank.spec().inside_diameter;
  if (!std::isfinite(spacing) || !(spacing > 0.0)) {
    throw std::invalid_argument("grid spacing = " + std::to_string(spacing) +
                                " m is not allowed: it must be a positive length");
  }
  if (diameter / spacing < 8.0) {
    throw std::invalid_argument(
        "grid spacing = " + std::to_string(spacing) +
        " m is too coarse for a tank of inside diameter " + std::to_string(diameter) +
        " m: at least 8 cells across the diameter are required (spacing <= " +
        std::to_string(diameter / 8.0) + " m)");
  }
  const int a = tank.axis_index();
  Eigen::Vector3d half_extent = Eigen::Vector3d::Constant(tank.radius());
  half_extent[a] = std::max(-tank.lower_end(), tank.upper_end());
  CutCellGrid grid;
  double count = 1.0;
  for (int d = 0; d < 3; ++d) {
    // One closed layer beyond the tank on each side; a node at the tank centre.
    const double cells_per_half = std::ceil(half_extent[d] / spacing - 1e-9) + 1.0;
    count *= 2.0 * cells_per_half;
    if (count > static_cast<double>(max_cells)) {
      throw std::invalid_argument("grid spacing = " + std::to_string(spacing) +
                                  " m needs more than the allowed " + std::to_string(max_cells) +
                                  " cells: use a coarser spacing");
    }
    grid.cells[d] = 2 * static_cast<int>(cells_per_half);
    grid.origin[d] = tank.spec().centre[d] - cells_per_half * spacing;
  }
  grid.spacing = spacing;
  grid.open_volume_fraction.assign(grid.cell_count(), 0.0);
  grid.wall_area.assign(grid.cell_count(), 0.0);
  grid.wall_normal.assign(grid.cell_count(), Eigen::Vector3d::Zero());
  grid.wall_centroid.assign(grid.cell_count(), Eigen::Vector3d::Zero());
  for (int d = 0; d < 3; ++d) {
    grid.open_area_fraction[static_cast<std::size_t>(d)].assign(grid.face_count(d), 0.0);
  }
  fill_cells(tank, grid);
  for (int d = 0; d < 3; ++d) {
    fill_faces(tank, grid, d);
  }
  return grid;
}

Eigen::Vector3d wall_area_vector(const CutCellGrid& grid, int i, int j, int k) {
  const double face_area = grid.spacing * grid.spacing;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int d = 0; d < 3; ++d) {
    const Eigen::Vector3i lower(i, j, k);
    const Eigen::Vector3i upper = lower + Eigen::Vector3i::Unit(d);
    const auto& aperture = grid.open_area_fraction[static_cast<std::size_t>(d)];
    sum[d] += aperture[grid.face_index(d, upper.x(), upper.y(), upper.z())] * face_area -
              aperture[grid.face_index(d, i, j, k)] * face_area;
  }
  return -sum;
}

std::size_t cut_cell_count(const CutCellGrid& grid) {
  std::size_t count = 0;
  for (std::size_t c = 0; c < grid.cell_count(); ++c) {
    const double f = grid.open_volume_fraction[c];
    if ((f > 0.0 && f < 1.0) || grid.wall_area[c] > 0.0) {
      ++count;
    }
  }
  return count;
}

double open_volume(const CutCellGrid& grid) {
  double sum = 0.0;
  for (const double f : grid.open_volume_fraction) {
    sum += f;
  }
  return sum * grid.cell_volume();
}

SmallCellReport close_small_cells(CutCellGrid& grid, double min_open_fraction) {
  if (!(min_open_fraction >= 0.0 && min_open_fraction < 1.0)) {
    throw std::invalid_argument("close_small_cells: min_open_fraction = " +
                                std::to_string(min_open_fraction) + " must be in [0, 1)");
  }
  SmallCellReport report;
  std::vector<char> closing(grid.cell_count(), 0);
  for (std::size_t c = 0; c < grid.cell_count(); ++c) {
    const double f = grid.open_volume_fraction[c];
    if (f > 0.0 && f < min_open_fraction) {
      closing[c] = 1;
      ++report.cells_closed;
      report.volume_removed += f * grid.cell_volume();
      report.largest_fraction_closed = std::max(report.largest_fraction_closed, f);
    }
  }
  const double face_area = grid.spacing * grid.spacing;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (!closing[c]) {
          continue;
        }
        for (int d = 0; d < 3; ++d) {
          for (int side = 0; side < 2; ++side) {
            Eigen::Vector3i face(i, j, k);
            face[d] += side;
            Eigen::Vector3i neighbour(i, j, k);
            neighbour[d] += side == 0 ? -1 : 1;
            double& aperture =
                grid.open_area_fraction[static_cast<std::size_t>(d)]
                                       [grid.face_index(d, face.x(), face.y(), face.z())];
            if (aperture > 0.0 && neighbour[d] >= 0 && neighbour[d] < grid.cells[d]) {
              const std::size_t n = grid.cell_index(neighbour.x(), neighbour.y(), neighbour.z());
              if (!closing[n]) {
                // The closed face joins the neighbour's wall; its centroid is taken at the face
                // centre (exact for a fully open face).
                Eigen::Vector3d face_centre =
                    grid.origin + grid.spacing * face.cast<double>() +
                    0.5 * grid.spacing * (Eigen::Vector3d::Ones() - Eigen::Vector3d::Unit(d));
                const double added = aperture * face_area;
                const double total = grid.wall_area[n] + added;
                grid.wall_centroid[n] =
                    (grid.wall_centroid[n] * grid.wall_area[n] + face_centre * added) / total;
                grid.wall_area[n] = total;
              }
            }
            aperture = 0.0;
          }
        }
        grid.open_volume_fraction[c] = 0.0;
        grid.wall_area[c] = 0.0;
        grid.wall_normal[c] = Eigen::Vector3d::Zero();
        grid.wall_centroid[c] = Eigen::Vector3d::Zero();
      }
    }
  }
  // Neighbours' normals follow from their (changed) apertures by the closed-surface identity.
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (closing[c] || grid.open_volume_fraction[c] <= 0.0) {
          continue;
        }
        bool touches = false;
        for (int d = 0; d < 3 && !touches; ++d) {
          for (int side = -1; side <= 1; side += 2) {
            Eigen::Vector3i neighbour(i, j, k);
            neighbour[d] += side;
            if (neighbour[d] >= 0 && neighbour[d] < grid.cells[d] &&
                closing[grid.cell_index(neighbour.x(), neighbour.y(), neighbour.z())]) {
              touches = true;
            }
          }
        }
        if (touches) {
          const Eigen::Vector3d vector = wall_area_vector(grid, i, j, k);
          grid.wall_normal[c] =
              vector.norm() > 0.0 ? Eigen::Vector3d(vector.normalized()) : Eigen::Vector3d::Zero();
        }
      }
    }
  }
  return report;
}

} // namespace sloshkit::mesher
