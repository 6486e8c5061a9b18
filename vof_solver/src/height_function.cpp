// Interface curvature by generalised height functions, Popinet 2009 (JCP 228:5838, sec. 3-4).
//
// 1. Heights. Along a direction d, the column through a cell is summed from the first pure-liquid
//    cell below to the first pure-gas cell above (at most `reach` cells away, "below" meaning
//    towards the liquid side); the interface sits at H = (a_liquid - 1/2) + sum c (cell units,
//    from the centre of the column's middle cell). When the nine columns of the 3x3 block around
//    the cell all have heights, with the middle one inside the cell's reach,
//      kappa = -s [H_xx (1 + H_y^2) + H_yy (1 + H_x^2) - 2 H_xy H_x H_y] / (1 + H_x^2 +
//      H_y^2)^{3/2} / h,
//    second-order centred differences, s = +1 where the liquid is on the low side of d (eq. 5 of
//    the paper with the sign making kappa = div n, n out of the liquid). The directions are tried
//    in the order of the normal's components.
// 2. Neighbour average: where no direction gives nine heights, the mean of the height-function
//    curvatures of the interfacial cells of the 3x3x3 block, if any (Basilisk, curvature.h). The
//    fits below carry an O(kappa) relative bias: each height is the column average of the
//    interface, off its centre value by ~ kappa h^2 (1 + slope^2)^{3/2} / 24, a bias that cancels
//    in the centred differences of one direction but not in a fit mixing directions.
// 3. Mixed heights (sec. 4): otherwise the interface positions of all
//    the heights found in the three directions of the block are fitted, if they are at least six
//    and mutually distinct, by the paraboloid z = a x^2 + b y^2 + c xy + d x + e y + f in a frame
//    whose z axis is the cell's interface normal; kappa = -2 [a (1 + e^2) + b (1 + d^2) - c d e] /
//    (1 + d^2 + e^2)^{3/2} / h.
// 4. Centroid fit: otherwise the same paraboloid is fitted to the centroids of the PLIC polygons of
//    the interfacial cells in the 3x3x3 block (5x5x5 if the block has fewer than six), weighted by
//    polygon area.
// Closed cells and cells outside the grid read as the nearest open value along the column (for a
// column that leaves the domain this makes the last cell repeat, so the search for a pure cell
// stops at the wall). With a contact angle (contact_angle.hpp) they read instead as the ghost
// values of the contact plane of the last open cell, and the missing heights of a block next to a
// wall are the ghost heights along the cell's contact plane (Afkhami & Bussmann 2008).

#include "sloshkit/vof_solver/height_function.hpp"

#include "sloshkit/vof_solver/contact_angle.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace sloshkit::vof {
namespace {

constexpr int reach = 5; ///< cells searched up and down a column for pure cells
constexpr double pure_tolerance = 1e-6;

struct Field {
  const mesher::CutCellGrid& grid;
  const std::vector<double>& c;
  const ContactCells* contact = nullptr; ///< with a contact angle: ghost values across walls

  bool open(const Eigen::Vector3i& p) const {
    return (p.array() >= 0).all() && (p.array() < grid.cells.array()).all() &&
           grid.open_volume_fraction[grid.cell_index(p.x(), p.y(), p.z())] > 0.0;
  }
  /// c at p; where p is closed or outside, the last open value walking from `from` to p (with a
  /// contact angle: the ghost value of the last open cell's contact plane, if it has one).
  double value(const Eigen::Vector3i& from, const Eigen::Vector3i& p) const {
    if (open(p)) {
      return c[grid.cell_index(p.x(), p.y(), p.z())];
    }
    Eigen::Vector3i q = from;
    Eigen::Vector3i last_open = from;
    double last = open(from) ? c[grid.cell_index(from.x(), from.y(), from.z())] : 0.0;
    const Eigen::Vector3i step = (p - from).cwiseSign();
    while (q != p) {
      for (int d = 0; d < 3; ++d) {
        if (q[d] != p[d]) {
          q[d] += step[d];
          break;
        }
      }
      if (!open(q)) {
        break;
      }
      last_open = q;
      last = c[grid.cell_index(q.x(), q.y(), q.z())];
    }
    return contact != nullptr && open(last_open) ? ghost_value(last_open, p, last) : last;
  }
  /// The contact-angle ghost value at closed p seen from open q: q's plane extended to p (its
  /// contact plane in a contact cell, its PLIC plane in another interfacial cell), q's value if q
  /// is pure.
  double ghost_value(const Eigen::Vector3i& q, const Eigen::Vector3i& p, double q_value) const {
    if (q_value <= interface_tolerance || q_value >= 1.0 - interface_tolerance) {
      return q_value;
    }
    if (const InterfacePlane* plane = contact->plane(grid.cell_index(q.x(), q.y(), q.z()))) {
      return ghost_volume_fraction(*plane, p - q);
    }
    return ghost_volume_fraction(reconstruct_plane(gather_stencil(grid, c, q.x(), q.y(), q.z())),
                                 p - q);
  }
};

/// Interface position along d (cell units from the centre of `base`, + along +d) in the column
/// through `base`, if the column holds exactly one crossing within reach.
std::optional<double> column_height(const Field& field, const Eigen::Vector3i& base, int d,
                                    int liquid_side) {
  // Walk "down" (towards -liquid_side... i.e. into the liquid) and "up" in local coordinate a,
  // position base + liquid_side * a e_d, a > 0 towards the gas.
  auto at = [&](int a) {
    Eigen::Vector3i p = base;
    p[d] += liquid_side * a;
    return field.value(base, p);
  };
  int top = 0;
  while (at(top) > pure_tolerance) {
    if (++top > reach) {
      return std::nullopt;
    }
  }
  int bottom = 0;
  while (at(bottom) < 1.0 - pure_tolerance) {
    if (--bottom < -reach) {
      return std::nullopt;
    }
  }
  if (bottom >= top) {
    return std::nullopt; // gas below liquid: not a single crossing
  }
  double height = bottom - 0.5;
  for (int a = bottom; a <= top; ++a) {
    height += at(a);
  }
  return liquid_side * height;
}

struct Point {
  Eigen::Vector3d position; ///< cell units from the centre of the cell whose curvature is sought
  double weight;
};

/// Paraboloid fit of kappa (1/cell) through points around `origin` with z along `normal`.
std::optional<double> paraboloid_curvature(const std::vector<Point>& points,
                                           const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& normal) {
  if (points.size() < 6) {
    return std::nullopt;
  }
  const Eigen::Vector3d e3 = normal.normalized();
  const Eigen::Vector3d helper =
      std::abs(e3.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = e3.cross(helper).normalized();
  const Eigen::Vector3d e2 = e3.cross(e1);
  Eigen::MatrixXd design(static_cast<Eigen::Index>(points.size()), 6);
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(points.size()));
  for (std::size_t p = 0; p < points.size(); ++p) {
    const Eigen::Vector3d r = points[p].position - origin;
    const double x = r.dot(e1), y = r.dot(e2), z = r.dot(e3);
    const double w = std::sqrt(points[p].weight);
    const Eigen::Index row = static_cast<Eigen::Index>(p);
    design.row(row) << w * x * x, w * y * y, w * x * y, w * x, w * y, w;
    rhs[row] = w * z;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < 6) {
    return std::nullopt;
  }
  const Eigen::VectorXd k = qr.solve(rhs);
  const double a = k[0], b = k[1], cxy = k[2], dx = k[3], ey = k[4];
  return -2.0 * (a * (1.0 + ey * ey) + b * (1.0 + dx * dx) - cxy * dx * ey) /
         std::pow(1.0 + dx * dx + ey * ey, 1.5);
}

/// Interface normal (out of the liquid) of cell p from its stencil (the contact normal in a
/// contact cell).
Eigen::Vector3d cell_normal(const Field& field, const Eigen::Vector3i& p) {
  if (field.contact != nullptr) {
    if (const InterfacePlane* plane =
            field.contact->plane(field.grid.cell_index(p.x(), p.y(), p.z()))) {
      return plane->normal;
    }
  }
  return mixed_youngs_centred_normal(gather_stencil(field.grid, field.c, p.x(), p.y(), p.z()));
}

struct CellCurvature {
  double kappa; ///< 1/cell
  CurvatureMethod method;
};

CellCurvature cell_curvature(const Field& field, const Eigen::Vector3i& cell, bool fallback) {
  const Eigen::Vector3d normal = cell_normal(field, cell);
  const bool contact_cell =
      field.contact != nullptr &&
      field.contact->plane(field.grid.cell_index(cell.x(), cell.y(), cell.z())) != nullptr;
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(normal[a]) > std::abs(normal[b]); });

  std::vector<Point> mixed;
  for (const int d : order) {
    const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
    const int liquid_side = normal[d] >= 0.0 ? 1 : -1; // liquid on the low side when n_d > 0
    std::array<std::optional<double>, 9> height;
    bool all = true;
    for (int o2 = -1; o2 <= 1; ++o2) {
      for (int o1 = -1; o1 <= 1; ++o1) {
        Eigen::Vector3i base = cell;
        base[t1] += o1;
        base[t2] += o2;
        std::optional<double> value;
        if (field.open(base)) {
          value = column_height(field, base, d, liquid_side);
        }
        height[static_cast<std::size_t>((o1 + 1) + 3 * (o2 + 1))] = value;
        if (!value) {
          all = false;
          continue;
        }
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
        position[t1] = o1;
        position[t2] = o2;
        position[d] = *value;
        // Keep interface points inside the 3x3x3 block, from directions not too oblique to the
        // interface (a column nearly tangent to it averages over a steep, curved piece).
        const bool usable =
            std::abs(*value) <= 1.5 && std::abs(normal[d]) >= 0.5 * std::abs(normal[order[0]]);
        const bool distinct =
            usable && std::none_of(mixed.begin(), mixed.end(), [&](const Point& q) {
              return (q.position - position).squaredNorm() < 0.25;
            });
        if (distinct) {
          mixed.push_back({position, 1.0});
        }
      }
    }
    if (!all && contact_cell && std::abs(normal[d]) > 1e-3) {
      // Ghost heights across the wall from the contact plane of the cell.
      const std::size_t n = field.grid.cell_index(cell.x(), cell.y(), cell.z());
      const std::array<double, 2> slope{-normal[t1] / normal[d], -normal[t2] / normal[d]};
      all = height[4].has_value() &&
            extrapolate_ghost_heights(height, slope,
                                      contact_line_offsets(*field.contact, n, d, *height[4])) &&
            std::all_of(height.begin(), height.end(),
                        [](const std::optional<double>& value) { return value.has_value(); });
    }
    if (all && std::abs(*height[4]) <= (fallback ? 1.5 : 0.5)) {
      auto H = [&](int o1, int o2) {
        return *height[static_cast<std::size_t>((o1 + 1) + 3 * (o2 + 1))];
      };
      const double hx = 0.5 * (H(1, 0) - H(-1, 0));
      const double hy = 0.5 * (H(0, 1) - H(0, -1));
      const double hxx = H(1, 0) - 2.0 * H(0, 0) + H(-1, 0);
      const double hyy = H(0, 1) - 2.0 * H(0, 0) + H(0, -1);
      const double hxy = 0.25 * (H(1, 1) - H(1, -1) - H(-1, 1) + H(-1, -1));
      const double kappa = -liquid_side *
                           (hxx * (1.0 + hy * hy) + hyy * (1.0 + hx * hx) - 2.0 * hxy * hx * hy) /
                           std::pow(1.0 + hx * hx + hy * hy, 1.5);
      return {kappa, CurvatureMethod::height_function};
    }
  }

  if (!fallback) {
    return {0.0, CurvatureMethod::none}; // pass 1 takes only heights crossing the cell itself
  }
  // Interface point of this cell: its PLIC polygon centroid.
  const double c_cell = field.c[field.grid.cell_index(cell.x(), cell.y(), cell.z())];
  const InterfacePlane plane{normal, plane_alpha(normal, c_cell)};
  const Eigen::Vector3d origin =
      polygon_centroid(plane_polygon(plane)) - Eigen::Vector3d::Constant(0.5);
  if (const std::optional<double> kappa = paraboloid_curvature(mixed, origin, normal)) {
    return {*kappa, CurvatureMethod::mixed_heights};
  }
  for (const int half_width : {1, 2}) {
    std::vector<Point> centroids;
    for (int e = -half_width; e <= half_width; ++e) {
      for (int b = -half_width; b <= half_width; ++b) {
        for (int a = -half_width; a <= half_width; ++a) {
          const Eigen::Vector3i p = cell + Eigen::Vector3i(a, b, e);
          if (!field.open(p)) {
            continue;
          }
          const double value = field.c[field.grid.cell_index(p.x(), p.y(), p.z())];
          if (value <= interface_tolerance || value >= 1.0 - interface_tolerance) {
            continue;
          }
          const Eigen::Vector3d m = cell_normal(field, p);
          const std::vector<Eigen::Vector3d> polygon = plane_polygon({m, plane_alpha(m, value)});
          if (polygon.size() < 3) {
            continue;
          }
          double area = 0.0;
          for (std::size_t t = 1; t + 1 < polygon.size(); ++t) {
            area += 0.5 * (polygon[t] - polygon[0]).cross(polygon[t + 1] - polygon[0]).norm();
          }
          centroids.push_back({polygon_centroid(polygon) - Eigen::Vector3d::Constant(0.5) +
                                   Eigen::Vector3d(a, b, e),
                               std::max(area, 1e-6)});
        }
      }
    }
    if (const std::optional<double> kappa = paraboloid_curvature(centroids, origin, normal)) {
      return {*kappa, CurvatureMethod::centroid_fit};
    }
  }
  return {0.0, CurvatureMethod::none};
}

} // namespace

namespace {

CurvatureField curvature_with(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                              const ContactCells* contact) {
  if (c.size() != grid.cell_count() || grid.open_volume_fraction.size() != grid.cell_count()) {
    throw std::invalid_argument("curvature: c must have one value per grid cell");
  }
  CurvatureField out;
  out.curvature.assign(grid.cell_count(), 0.0);
  out.method.assign(grid.cell_count(), CurvatureMethod::none);
  const Field field{grid, c, contact};
  const int nx = grid.cells.x(), ny = grid.cells.y(), nz = grid.cells.z();
  auto interfacial = [&](std::size_t n) {
    return grid.open_volume_fraction[n] > 0.0 && c[n] > interface_tolerance &&
           c[n] < 1.0 - interface_tolerance;
  };
  // Pass 1: height functions. Pass 2: the other cells, from pass-1 results and fits.
  std::vector<CurvatureMethod> first_pass; // read-only copy in pass 2 (no read/write race)
  for (const bool fallback : {false, true}) {
    if (fallback) {
      first_pass = out.method;
    }
#pragma omp parallel for collapse(2) schedule(dynamic, 8)
    for (int k = 0; k < nz; ++k) {
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
          const std::size_t n = grid.cell_index(i, j, k);
          if (!interfacial(n) || (fallback && first_pass[n] == CurvatureMethod::height_function)) {
            continue;
          }
          if (fallback) {
            double sum = 0.0;
            int count = 0;
            for (int e = -1; e <= 1; ++e) {
              for (int b = -1; b <= 1; ++b) {
                for (int a = -1; a <= 1; ++a) {
                  const Eigen::Vector3i p(i + a, j + b, k + e);
                  if (!field.open(p)) {
                    continue;
                  }
                  const std::size_t m = grid.cell_index(p.x(), p.y(), p.z());
                  if (first_pass[m] == CurvatureMethod::height_function) {
                    sum += out.curvature[m];
                    ++count;
                  }
                }
              }
            }
            if (count > 0) {
              out.curvature[n] = sum / count;
              out.method[n] = CurvatureMethod::neighbour_average;
              continue;
            }
          }
          const CellCurvature result = cell_curvature(field, Eigen::Vector3i(i, j, k), fallback);
          out.curvature[n] = result.kappa / grid.spacing;
          out.method[n] = result.method;
        }
      }
    }
  }
  return out;
}

} // namespace

CurvatureField curvature(const mesher::CutCellGrid& grid, const std::vector<double>& c) {
  return curvature_with(grid, c, nullptr);
}

CurvatureField curvature(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                         double contact_angle) {
  const ContactCells contact = find_contact_cells(grid, c, contact_angle);
  return curvature_with(grid, c, &contact);
}

} // namespace sloshkit::vof
