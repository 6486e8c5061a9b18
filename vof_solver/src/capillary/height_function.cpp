// Interface curvature by generalised height functions, Popinet 2009 (JCP 228:5838, sec. 3-4),
// in the order of Basilisk's curvature.h.
//
// 1. Heights. Along a direction d, the column through a cell is summed from the first pure-liquid
//    cell below to the first pure-gas cell above (at most `reach` cells away, "below" meaning
//    towards the liquid side); the interface sits at H = (a_liquid - 1/2) + sum c (cell units,
//    from the centre of the column's middle cell). When the nine columns of the 3x3 block around
//    the cell all have heights (the middle one may cross a neighbour of the cell),
//      kappa = -s [H_xx (1 + H_y^2) + H_yy (1 + H_x^2) - 2 H_xy H_x H_y] / (1 + H_x^2 +
//      H_y^2)^{3/2} / h,
//    centred differences, H_xx and H_yy filtered over the three rows with weights 1/5, 1, 1/5
//    (Basilisk), s = +1 where the liquid is on the low side of d (eq. 5 of the paper with the sign
//    making kappa = div n, n out of the liquid). Directions in the order of the normal's
//    components.
// 2. Mixed heights (sec. 4): otherwise the interface points of the heights found in the 3x3
//    blocks of all three directions (crossings inside the 3x3x3 block, from directions with
//    |n_d| >= |n|_max / 2), if at least nine are independent (more than half a cell apart), plus
//    the cell's own PLIC centroid with weight 100 x its polygon area, are fitted by the paraboloid
//    z = a x^2 + b y^2 + c xy + d x + e y + f in a frame whose z axis is the cell's normal;
//    kappa = -2 [a (1 + e^2) + b (1 + d^2) - c d e] / (1 + d^2 + e^2)^{3/2} / h.
//    Pinning the fit to the cell's own centroid makes its curvature respond to the cell's own
//    volume fraction. Without that (a neighbour average in its place, or an unpinned fit) a drop
//    at R/h = 6.4 drifts off its symmetric position exponentially and breaks up: the capillary
//    force then has no restoring response to a rigid displacement (measured,
//    st_static_drop_test). The price: each height is the column average of the interface, off its
//    centre value by ~ kappa h^2 (1 + slope^2)^{3/2} / 24; that cancels in the centred differences
//    of one direction but not in a fit mixing directions, so mixed-height curvatures carry a bias
//    of a few to ten per cent that does not converge (curvature_sphere_test).
// 3. Neighbour average: otherwise the mean of the curvatures from 1-2 of the 3x3x3 block.
// 4. Centroid fit: otherwise the same paraboloid through the area-weighted centroids of the PLIC
//    polygons of the interfacial cells of the 3x3x3 block (5x5x5 if too few).
// |kappa| is limited to 1/h. Closed cells read as the nearest open value along the column (for a
// column that meets a wall the last open cell repeats, so the search for a pure cell stops at the
// wall). With a contact angle (contact_angle.hpp) they read instead as the ghost values of the
// contact plane of the last open cell, and the heights of a contact cell's block missing across a
// wall are the ghost heights along its contact plane (Afkhami & Bussmann 2008); the columns then
// read cut cells as whole cubes completed by their plane extended into the wall (Tavares et al.
// 2024; CompletedCells below), since c is the liquid per open volume. Columns of the 3x3
// block outside the grid box are mirrored into it: without a contact angle the box walls are
// symmetry planes (90 degrees on grid-aligned walls). A block that meets a cut wall (at 90 degrees
// always; with another angle in a contact cell on a cut wall and in the blocks around it) instead
// reads the plain columns and completes them across the wall by the interface's mirror image at
// the slope the angle imposes (add_mirror_heights, docs/contact_angle.md item 6).

#include "sloshkit/vof_solver/height_function.hpp"

#include "cut_cell_geometry.hpp"

#include "sloshkit/vof_solver/contact_angle.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

namespace sloshkit::vof {
namespace {

constexpr int reach = 5; ///< cells searched up and down a column for pure cells
constexpr double pure_tolerance = 1e-6;
/// Pure cut cells open less than this keep the plain column value (c a) instead of the neighbour
/// fill of CompletedCells: their closed part is most of the cube, and the neighbour's plane
/// extended across it is an extrapolation over up to a cell that the column then reads as liquid.
/// Measured: filling every pure cut cell gave a gas jet of 16.5 u_cap between two pure
/// gas cut cells (open 0.18) under the meniscus foot in the SPICEsat zero-g test; from 0.3 up the
/// jet is gone (2.7 u_cap) and the 40 deg meniscus keeps its accuracy (radius 2.1 %, jump 1.1 %;
/// 0.5: 3.4 %, 1.7 %; no neighbour fill: 3.5 %, 2.5 %).
constexpr double neighbour_fill_min_open_fraction = 0.3;

/// A cut cell's liquid plane completed into its closed part (Tavares, Josserand, Limare,
/// Lopez-Herrera & Popinet 2024, "A coupled VOF/embedded boundary method to model two-phase flows
/// on arbitrary solid surfaces"; Basilisk contact-embed.h): c is the liquid per OPEN volume, but a
/// height column sums its cells as fractions of whole cubes. The cell's plane n . xi <= alpha
/// (the contact plane in a contact cell, else the MYC plane) is placed so that it holds the
/// liquid c a of the open part {n_w . xi <= beta} (a the open fraction, n_w the wall normal,
/// beta with plane_volume(n_w, beta) = a); the column then reads the fraction of the whole cube
/// below that plane, i.e. the closed part is filled by the interface extended into the wall.
/// A pure cut cell next (along a column direction d) to completed cells, and open at least
/// neighbour_fill_min_open_fraction, has its closed part filled by their planes extended to it
/// (the mean over the one or two such neighbours): above a contact cell on a steep wall the
/// extended interface rises through the closed part of the gas cell.
struct CompletedCells {
  std::vector<std::int32_t> index;           ///< per cell: index into `planes`, -1 if not completed
  std::vector<InterfacePlane> planes;        ///< the planes fitted to the open part
  std::vector<double> cube_fraction;         ///< per plane: fraction of the cube below it
  std::vector<std::int32_t> neighbour_index; ///< per cell: index into `neighbour_fill`, or -1
  /// per pure cut cell next to completed cells: its column value along d = 0, 1, 2 (NaN where
  /// no completed cell is next to it along d)
  std::vector<std::array<double, 3>> neighbour_fill;
};

/// A fixed-capacity list on the stack. The polygons and face sets below are built for every cut
/// cell next to the interface in every step (and clipped in every Newton iteration of its plane),
/// so they must not allocate.
template <class T, std::size_t Capacity> class FixedList {
 public:
  void push_back(const T& value) {
    if (count_ == Capacity) {
      throw std::logic_error("height_function: a cut-cell polygon exceeded its vertex bound");
    }
    item_[count_++] = value;
  }
  std::size_t size() const { return count_; }
  const T& operator[](std::size_t m) const { return item_[m]; }
  T* begin() { return item_.data(); }
  T* end() { return item_.data() + count_; }
  const T* begin() const { return item_.data(); }
  const T* end() const { return item_.data() + count_; }

 private:
  std::array<T, Capacity> item_{};
  std::size_t count_ = 0;
};

/// A convex polygon: a cube face (4 vertices) or a plane section of the cube (at most 6), clipped
/// by at most two planes, has at most 8 vertices.
using Polygon = FixedList<Eigen::Vector3d, 8>;
/// The boundary of the open part of a cut cube: at most its 6 clipped faces and the wall.
using Faces = FixedList<Polygon, 7>;

Eigen::Vector3d area_vector(const Polygon& polygon) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t v = 0; v < polygon.size(); ++v) {
    sum += 0.5 * polygon[v].cross(polygon[(v + 1) % polygon.size()]);
  }
  return sum;
}

/// The boundary of the open part of the unit cube, {n_w . xi <= beta}, as outward polygons.
Faces open_part_faces(const Eigen::Vector3d& wall_normal, double beta) {
  Faces faces;
  for (int d = 0; d < 3; ++d) {
    const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
    for (const int side : {0, 1}) {
      Polygon face;
      for (const auto& corner : {std::array<int, 2>{0, 0}, std::array<int, 2>{1, 0},
                                 std::array<int, 2>{1, 1}, std::array<int, 2>{0, 1}}) {
        Eigen::Vector3d x;
        x[d] = side;
        x[t1] = corner[0];
        x[t2] = corner[1];
        face.push_back(x);
      }
      if (area_vector(face)[d] * (side == 1 ? 1.0 : -1.0) < 0.0) {
        std::reverse(face.begin(), face.end());
      }
      face = detail::clipped_by_plane(face, wall_normal, beta);
      if (face.size() >= 3) {
        faces.push_back(face);
      }
    }
  }
  Polygon wall;
  for (const Eigen::Vector3d& x : plane_polygon({wall_normal, beta})) {
    wall.push_back(x);
  }
  if (area_vector(wall).dot(wall_normal) < 0.0) {
    std::reverse(wall.begin(), wall.end());
  }
  if (wall.size() >= 3) {
    faces.push_back(wall);
  }
  return faces;
}

struct VolumeBelow {
  double volume;
  double rate; ///< d volume / d alpha = cap area / |n|
};

/// Volume of the polyhedron bounded by `faces` (outward) cut by n . xi <= alpha: the divergence
/// theorem V = (1/3) sum_f x_f . A_f, the cap on the plane closing the surface (its area vector
/// is minus the sum of the others).
VolumeBelow volume_below(const Faces& faces, const Eigen::Vector3d& n, double alpha) {
  double sum = 0.0;
  Eigen::Vector3d cap = Eigen::Vector3d::Zero();
  for (const Polygon& face : faces) {
    const Polygon part = detail::clipped_by_plane(face, n, alpha);
    if (part.size() < 3) {
      continue;
    }
    const Eigen::Vector3d area = area_vector(part);
    sum += part[0].dot(area);
    cap -= area;
  }
  sum += alpha / n.squaredNorm() * n.dot(cap);
  return {sum / 3.0, cap.norm() / n.norm()};
}

/// The plane of normal n holding the fraction c of the open part of a cut cell: Newton on alpha
/// from the whole-cube plane, kept inside a bisection bracket (the volume is monotone in alpha).
InterfacePlane plane_in_open_part(const Eigen::Vector3d& n, double c, const Faces& faces) {
  double lo = 0.0, hi = 0.0;
  for (int d = 0; d < 3; ++d) {
    lo += std::min(n[d], 0.0);
    hi += std::max(n[d], 0.0);
  }
  const double open = volume_below(faces, n, hi).volume;
  const double target = c * open;
  double alpha = std::clamp(plane_alpha(n, c), lo, hi);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const VolumeBelow below = volume_below(faces, n, alpha);
    const double residual = below.volume - target;
    if (std::abs(residual) <= 1e-14 * open) {
      break;
    }
    (residual < 0.0 ? lo : hi) = alpha;
    const double newton = below.rate > 0.0 ? alpha - residual / below.rate : lo - 1.0;
    alpha = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
  }
  return {n, alpha};
}

/// The column value along each direction of the pure cut cell p (open fraction a, value c_p)
/// next to completed cells: c_p a + the liquid of its closed part below their extended planes.
std::array<double, 3> neighbour_fill(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                                     const CompletedCells& completed, const Eigen::Vector3i& p) {
  const std::size_t n = grid.cell_index(p.x(), p.y(), p.z());
  const double open_fraction = grid.open_volume_fraction[n];
  const Eigen::Vector3d solid_normal = -grid.wall_normal[n] / grid.wall_normal[n].lpNorm<1>();
  const Faces closed_faces =
      open_part_faces(solid_normal, plane_alpha(solid_normal, 1.0 - open_fraction));
  std::array<double, 3> out;
  out.fill(std::numeric_limits<double>::quiet_NaN());
  for (int d = 0; d < 3; ++d) {
    double closed_liquid = 0.0;
    int planes = 0;
    for (const int side : {-1, 1}) {
      Eigen::Vector3i q = p;
      q[d] += side;
      if ((q.array() < 0).any() || (q.array() >= grid.cells.array()).any()) {
        continue;
      }
      const std::int32_t m = completed.index[grid.cell_index(q.x(), q.y(), q.z())];
      if (m < 0) {
        continue;
      }
      const InterfacePlane& plane = completed.planes[static_cast<std::size_t>(m)];
      const Eigen::Vector3d offset = (p - q).cast<double>();
      closed_liquid +=
          volume_below(closed_faces, plane.normal, plane.alpha - plane.normal.dot(offset)).volume;
      ++planes;
    }
    if (planes > 0) {
      out[static_cast<std::size_t>(d)] = c[n] * open_fraction + closed_liquid / planes;
    }
  }
  return out;
}

CompletedCells complete_cut_cells(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                                  const ContactCells& contact) {
  CompletedCells out;
  out.index.assign(grid.cell_count(), -1);
  std::vector<Eigen::Vector3i> cells;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        const double open = grid.open_volume_fraction[n];
        if (open > 0.0 && open < 1.0 && grid.wall_area[n] > 0.0 && c[n] > interface_tolerance &&
            c[n] < 1.0 - interface_tolerance) {
          out.index[n] = static_cast<std::int32_t>(cells.size());
          cells.emplace_back(i, j, k);
        }
      }
    }
  }
  out.planes.resize(cells.size());
  out.cube_fraction.resize(cells.size());
  const auto count = static_cast<std::ptrdiff_t>(cells.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::ptrdiff_t m = 0; m < count; ++m) {
    const Eigen::Vector3i& p = cells[static_cast<std::size_t>(m)];
    const std::size_t n = grid.cell_index(p.x(), p.y(), p.z());
    const Eigen::Vector3d wall_normal =
        grid.wall_normal[n] / grid.wall_normal[n].lpNorm<1>(); // out of the fluid
    const Faces faces =
        open_part_faces(wall_normal, plane_alpha(wall_normal, grid.open_volume_fraction[n]));
    const InterfacePlane* plane = contact.plane(n);
    const Eigen::Vector3d normal =
        plane != nullptr
            ? plane->normal
            : mixed_youngs_centred_normal(gather_stencil(grid, c, p.x(), p.y(), p.z()));
    const InterfacePlane fitted = plane_in_open_part(normal, c[n], faces);
    out.planes[static_cast<std::size_t>(m)] = fitted;
    out.cube_fraction[static_cast<std::size_t>(m)] = plane_volume(fitted.normal, fitted.alpha);
  }
  // The pure cut cells next to completed ones.
  out.neighbour_index.assign(grid.cell_count(), -1);
  std::vector<Eigen::Vector3i> neighbours;
  for (const Eigen::Vector3i& q : cells) {
    for (int d = 0; d < 3; ++d) {
      for (const int side : {-1, 1}) {
        Eigen::Vector3i p = q;
        p[d] += side;
        if ((p.array() < 0).any() || (p.array() >= grid.cells.array()).any()) {
          continue;
        }
        const std::size_t n = grid.cell_index(p.x(), p.y(), p.z());
        const double open = grid.open_volume_fraction[n];
        if (open >= neighbour_fill_min_open_fraction && open < 1.0 && grid.wall_area[n] > 0.0 &&
            out.index[n] < 0 && out.neighbour_index[n] < 0) {
          out.neighbour_index[n] = static_cast<std::int32_t>(neighbours.size());
          neighbours.push_back(p);
        }
      }
    }
  }
  out.neighbour_fill.resize(neighbours.size());
  const auto neighbour_count = static_cast<std::ptrdiff_t>(neighbours.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::ptrdiff_t m = 0; m < neighbour_count; ++m) {
    out.neighbour_fill[static_cast<std::size_t>(m)] =
        neighbour_fill(grid, c, out, neighbours[static_cast<std::size_t>(m)]);
  }
  return out;
}

struct Field {
  const mesher::CutCellGrid& grid;
  const std::vector<double>& c;
  const ContactCells* contact = nullptr;     ///< with a contact angle: ghost values across walls
  const CompletedCells* completed = nullptr; ///< with a contact angle: cut cells completed
  /// Number of this curvature evaluation, unique in the process (ColumnHeightCache).
  std::uint64_t evaluation = 0;
  /// With a contact angle: the angle (rad), and the same c without the contact model (no ghost
  /// values, no completed cells), whose columns the cut-wall mirror heights read.
  double contact_angle = 0.5 * 3.14159265358979323846;
  const Field* plain = nullptr;
  /// Box faces as mirror planes (90 degrees on grid-aligned walls): in the plain curvature, not
  /// in the plain columns read under a contact angle, whose box faces are walls at that angle.
  bool box_faces_mirror = true;

  /// The column value of open cell n: c, or the completed cube fraction of a cut cell.
  double column_value(std::size_t n) const {
    if (completed != nullptr && completed->index[n] >= 0) {
      return completed->cube_fraction[static_cast<std::size_t>(completed->index[n])];
    }
    return c[n];
  }

  bool open(const Eigen::Vector3i& p) const { return detail::open_cell(grid, p); }
  /// c at p; where p is closed or outside, the last open value walking from `from` to p (with a
  /// contact angle: the ghost value of the last open cell's contact plane, if it has one).
  double value(const Eigen::Vector3i& from, const Eigen::Vector3i& p) const {
    if (open(p)) {
      return column_value(grid.cell_index(p.x(), p.y(), p.z()));
    }
    Eigen::Vector3i q = from;
    Eigen::Vector3i last_open = from;
    double last = open(from) ? column_value(grid.cell_index(from.x(), from.y(), from.z())) : 0.0;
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
      last = column_value(grid.cell_index(q.x(), q.y(), q.z()));
    }
    return contact != nullptr && open(last_open) ? ghost_value(last_open, p, last) : last;
  }
  /// The value of p in a column along d through `from`: value(), or the filled value of a pure
  /// cut cell next to completed cells along d (CompletedCells).
  double column_entry(const Eigen::Vector3i& from, const Eigen::Vector3i& p, int d) const {
    if (completed != nullptr && open(p)) {
      const std::int32_t m = completed->neighbour_index[grid.cell_index(p.x(), p.y(), p.z())];
      if (m >= 0) {
        const double fill =
            completed->neighbour_fill[static_cast<std::size_t>(m)][static_cast<std::size_t>(d)];
        if (!std::isnan(fill)) {
          return fill;
        }
      }
    }
    return value(from, p);
  }
  /// The contact-angle ghost value at closed p seen from open q: q's plane extended to p (its
  /// contact plane in a contact cell, its PLIC plane in another interfacial cell), q's value if q
  /// is pure.
  double ghost_value(const Eigen::Vector3i& q, const Eigen::Vector3i& p, double q_value) const {
    if (q_value <= interface_tolerance || q_value >= 1.0 - interface_tolerance) {
      return q_value;
    }
    const std::size_t n = grid.cell_index(q.x(), q.y(), q.z());
    if (completed != nullptr && completed->index[n] >= 0) {
      return ghost_volume_fraction(completed->planes[static_cast<std::size_t>(completed->index[n])],
                                   p - q);
    }
    if (const InterfacePlane* plane = contact->plane(n)) {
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
  // Each entry is read once and kept for the sum: a read past a wall can reconstruct a plane for
  // its ghost value.
  std::array<double, 2 * reach + 1> entry{}; // entry[a + reach] is the column entry at a
  auto read = [&](int a) {
    Eigen::Vector3i p = base;
    p[d] += liquid_side * a;
    entry[static_cast<std::size_t>(a + reach)] = field.column_entry(base, p, d);
    return entry[static_cast<std::size_t>(a + reach)];
  };
  int top = 0;
  while (read(top) > pure_tolerance) {
    if (++top > reach) {
      return std::nullopt;
    }
  }
  int bottom = 0;
  double below = entry[static_cast<std::size_t>(reach)];
  while (below < 1.0 - pure_tolerance) {
    if (--bottom < -reach) {
      return std::nullopt;
    }
    below = read(bottom);
  }
  if (bottom >= top) {
    return std::nullopt; // gas below liquid: not a single crossing
  }
  double height = bottom - 0.5;
  for (int a = bottom; a <= top; ++a) {
    height += entry[static_cast<std::size_t>(a + reach)];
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

/// A column base outside the grid box, reflected across the box face it crossed: the box walls
/// act as symmetry planes for the heights (a 90 degree contact angle on grid-aligned walls; the
/// symmetry half or octant of a wave or a drop then has the curvature of the whole).
Eigen::Vector3i mirrored_into_box(const mesher::CutCellGrid& grid, Eigen::Vector3i p) {
  for (int d = 0; d < 3; ++d) {
    if (p[d] < 0) {
      p[d] = -1 - p[d];
    } else if (p[d] >= grid.cells[d]) {
      p[d] = 2 * grid.cells[d] - 1 - p[d];
    }
  }
  return p;
}

/// Heights along d of the nine columns through the 3x3 block around `cell` normal to d, entry
/// (o1 + 1) + 3 (o2 + 1) for the offsets o1 along (d + 1) % 3 and o2 along (d + 2) % 3.
using BlockHeights = std::array<std::optional<double>, 9>;

/// The column heights one thread has found in the current curvature evaluation, per (base cell,
/// d, liquid side). Neighbouring interfacial cells share six of the nine columns of their 3x3
/// blocks, so without it each column is summed up to nine times per direction. A column height
/// is a function of the field alone, so a cached value is the one column_height would return:
/// the curvature has the same bits. One cache per thread (no sharing between the threads of the
/// dynamic schedule); entries of an earlier evaluation are recognised by their stamp, so nothing
/// is cleared between evaluations.
class ColumnHeightCache {
 public:
  std::optional<double> height(const Field& field, const Eigen::Vector3i& base, int d,
                               int liquid_side) {
    const std::size_t entries = 6 * field.grid.cell_count();
    if (stamp_.size() != entries) {
      stamp_.assign(entries, 0);
      value_.assign(entries, 0.0);
    }
    const std::size_t key = 6 * field.grid.cell_index(base.x(), base.y(), base.z()) +
                            2 * static_cast<std::size_t>(d) + (liquid_side > 0 ? 1 : 0);
    // Stamps: 2 x evaluation with a height, 2 x evaluation + 1 without one.
    if (stamp_[key] == 2 * field.evaluation) {
      return value_[key];
    }
    if (stamp_[key] == 2 * field.evaluation + 1) {
      return std::nullopt;
    }
    const std::optional<double> found = column_height(field, base, d, liquid_side);
    stamp_[key] = 2 * field.evaluation + (found ? 0 : 1);
    value_[key] = found.value_or(0.0);
    return found;
  }

 private:
  std::vector<std::uint64_t> stamp_;
  std::vector<double> value_;
};

/// One cache per thread and per kind of field: with a contact angle the step reads both the
/// contact model's columns and the plain ones (Field::plain), whose entries would evict each other.
ColumnHeightCache& thread_column_cache(const Field& field) {
  thread_local ColumnHeightCache with_contact_model;
  thread_local ColumnHeightCache plain;
  return field.contact != nullptr ? with_contact_model : plain;
}

/// A number per curvature evaluation, never 0 (the stamp of a fresh cache).
std::uint64_t next_evaluation() {
  static std::atomic<std::uint64_t> count{0};
  return ++count;
}

BlockHeights block_heights(const Field& field, const Eigen::Vector3i& cell, int d,
                           int liquid_side) {
  const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
  BlockHeights height;
  for (int o2 = -1; o2 <= 1; ++o2) {
    for (int o1 = -1; o1 <= 1; ++o1) {
      Eigen::Vector3i base = cell;
      base[t1] += o1;
      base[t2] += o2;
      if (field.box_faces_mirror) { // with a contact angle: the contact plane's ghost heights
        base = mirrored_into_box(field.grid, base);
      }
      if (field.open(base)) {
        height[static_cast<std::size_t>((o1 + 1) + 3 * (o2 + 1))] =
            thread_column_cache(field).height(field, base, d, liquid_side);
      }
    }
  }
  return height;
}

/// Height-function curvature (1/cell) from nine heights along one direction, if all exist.
/// The second derivatives are the centred differences of the middle row filtered with weight 1/5
/// on the two outer rows (Basilisk curvature.h): the plain five-point differences let an
/// oscillating mode of the heights grow when the curvature drives surface tension.
std::optional<double> height_function_curvature(const BlockHeights& height, int liquid_side) {
  constexpr double filter = 0.2;
  if (!std::all_of(height.begin(), height.end(),
                   [](const std::optional<double>& value) { return value.has_value(); })) {
    return std::nullopt;
  }
  auto H = [&](int o1, int o2) {
    return *height[static_cast<std::size_t>((o1 + 1) + 3 * (o2 + 1))];
  };
  const double hx = 0.5 * (H(1, 0) - H(-1, 0));
  const double hy = 0.5 * (H(0, 1) - H(0, -1));
  const double hxx =
      (filter * (H(1, 1) - 2.0 * H(0, 1) + H(-1, 1)) + (H(1, 0) - 2.0 * H(0, 0) + H(-1, 0)) +
       filter * (H(1, -1) - 2.0 * H(0, -1) + H(-1, -1))) /
      (1.0 + 2.0 * filter);
  const double hyy =
      (filter * (H(1, 1) - 2.0 * H(1, 0) + H(1, -1)) + (H(0, 1) - 2.0 * H(0, 0) + H(0, -1)) +
       filter * (H(-1, 1) - 2.0 * H(-1, 0) + H(-1, -1))) /
      (1.0 + 2.0 * filter);
  const double hxy = 0.25 * (H(1, 1) - H(1, -1) - H(-1, 1) + H(-1, -1));
  return -liquid_side * (hxx * (1.0 + hy * hy) + hyy * (1.0 + hx * hx) - 2.0 * hxy * hx * hy) /
         std::pow(1.0 + hx * hx + hy * hy, 1.5);
}

/// In a contact cell, the heights of the block missing across the wall become ghost heights along
/// the cell's contact plane (Afkhami & Bussmann 2008, eq. 9-10; contact_angle.hpp). A missing
/// corner is then set to H(o1, 0) + H(0, o2) - H(0, 0): the ghost row gets the second difference
/// of the row beside it rather than that of a plane, so the 1/5-weighted outer rows of the
/// filtered second differences do not pull the contact-cell curvature towards zero (with the
/// planar corners of extrapolate_ghost_heights the 40 deg cap on a box wall was 9.2 % low, 6.0 %
/// with these; st_contact_curvature_test).
void add_ghost_heights(const Field& field, const Eigen::Vector3i& cell, int d,
                       const Eigen::Vector3d& normal, BlockHeights& height) {
  if (field.contact == nullptr || !height[4] || !(std::abs(*height[4]) <= 0.5) ||
      !(std::abs(normal[d]) > 1e-3)) {
    return;
  }
  const std::size_t n = field.grid.cell_index(cell.x(), cell.y(), cell.z());
  if (field.contact->plane(n) == nullptr ||
      std::all_of(height.begin(), height.end(),
                  [](const std::optional<double>& value) { return value.has_value(); })) {
    return;
  }
  const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
  const std::array<double, 2> slope{-normal[t1] / normal[d], -normal[t2] / normal[d]};
  std::array<bool, 4> corner_missing{};
  for (int corner = 0; corner < 4; ++corner) {
    corner_missing[static_cast<std::size_t>(corner)] =
        !height[static_cast<std::size_t>(2 * (corner & 1) + 6 * (corner >> 1))];
  }
  extrapolate_ghost_heights(height, slope, contact_line_offsets(*field.contact, n, d, *height[4]));
  for (int corner = 0; corner < 4; ++corner) {
    if (!corner_missing[static_cast<std::size_t>(corner)]) {
      continue;
    }
    const int o1 = 2 * (corner & 1) - 1, o2 = 2 * (corner >> 1) - 1;
    const std::optional<double>& edge1 = height[static_cast<std::size_t>((o1 + 1) + 3)];
    const std::optional<double>& edge2 = height[static_cast<std::size_t>(1 + 3 * (o2 + 1))];
    if (edge1 && edge2) {
      height[static_cast<std::size_t>((o1 + 1) + 3 * (o2 + 1))] = *edge1 + *edge2 - *height[4];
    }
  }
}

/// A wall plane in the coordinates of a height block: cell units from the middle column's centre.
struct BlockWall {
  Eigen::Vector2d point;    ///< where the wall crosses the level of the middle height, (t1, t2)
  Eigen::Vector2d normal;   ///< unit, the wall normal projected on (t1, t2), out of the fluid
  double rise_per_distance; ///< n_wd / |n_wt|: the 90 degree slope of H along `normal`
};

/// The wall patch of the cut cells at the (nominal) column bases `bases` (area-weighted mean) in
/// block coordinates, if it meets the columns at a usable angle (|n_wt| >= 1/2; a wall facing the
/// columns has no 90 degree crossing in this direction). A base outside the grid box stands for
/// its mirror image in the box (mirrored_into_box), whose patch is reflected back across the box
/// face.
std::optional<BlockWall> block_wall(const Field& field, const Eigen::Vector3i& cell, int d,
                                    double middle_height,
                                    const FixedList<Eigen::Vector3i, 8>& bases) {
  const mesher::CutCellGrid& grid = field.grid;
  Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d area_centroid = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (const Eigen::Vector3i& base : bases) {
    const Eigen::Vector3i real = mirrored_into_box(grid, base);
    const std::size_t n = grid.cell_index(real.x(), real.y(), real.z());
    Eigen::Vector3d normal = grid.wall_normal[n];
    Eigen::Vector3d centroid = grid.wall_centroid[n];
    for (int e = 0; e < 3; ++e) {
      if (real[e] != base[e]) {
        const double face = grid.origin[e] + (base[e] < 0 ? 0.0 : grid.cells[e] * grid.spacing);
        normal[e] = -normal[e];
        centroid[e] = 2.0 * face - centroid[e];
      }
    }
    area_normal += grid.wall_area[n] * normal;
    area_centroid += grid.wall_area[n] * centroid;
    area += grid.wall_area[n];
  }
  if (!(area > 0.0)) {
    return std::nullopt;
  }
  const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
  const Eigen::Vector3d wall_normal = area_normal.normalized();
  const Eigen::Vector2d tangential(wall_normal[t1], wall_normal[t2]);
  if (tangential.norm() < 0.5) {
    return std::nullopt;
  }
  const Eigen::Vector3d centre =
      grid.origin + grid.spacing * (cell.cast<double>().array() + 0.5).matrix();
  const Eigen::Vector3d point = (area_centroid / area - centre) / grid.spacing;
  const Eigen::Vector2d normal = tangential.normalized();
  const double rise = wall_normal[d] / tangential.norm();
  // n_w . (x - p) = 0 at x_d = H: the line moves by -rise (H - p_d) along `normal`.
  return BlockWall{Eigen::Vector2d(point[t1], point[t2]) -
                       rise * (middle_height - point[d]) * normal,
                   normal, rise};
}

/// Centroid (block coordinates) of the part of the column footprint at offset o, the unit square
/// around it, on the fluid side of `wall`: the point a cut column's height belongs to, since it is
/// the mean interface height over that part. The square's centre if the part is empty.
Eigen::Vector2d footprint_centroid(const Eigen::Vector2d& o, const BlockWall& wall) {
  FixedList<Eigen::Vector2d, 8> clipped;
  const std::array<Eigen::Vector2d, 4> square{
      o + Eigen::Vector2d(-0.5, -0.5), o + Eigen::Vector2d(0.5, -0.5),
      o + Eigen::Vector2d(0.5, 0.5), o + Eigen::Vector2d(-0.5, 0.5)};
  auto side = [&](const Eigen::Vector2d& x) { return wall.normal.dot(x - wall.point); };
  for (std::size_t v = 0; v < square.size(); ++v) {
    const Eigen::Vector2d& a = square[v];
    const Eigen::Vector2d& b = square[(v + 1) % square.size()];
    const double sa = side(a), sb = side(b);
    if (sa <= 0.0) {
      clipped.push_back(a);
    }
    if ((sa < 0.0) != (sb < 0.0) && sa != sb) {
      clipped.push_back(a + sa / (sa - sb) * (b - a));
    }
  }
  double area = 0.0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  for (std::size_t v = 0; v < clipped.size(); ++v) {
    const Eigen::Vector2d& a = clipped[v];
    const Eigen::Vector2d& b = clipped[(v + 1) % clipped.size()];
    const double cross = a.x() * b.y() - a.y() * b.x();
    area += 0.5 * cross;
    moment += cross * (a + b) / 6.0;
  }
  return area > 1e-12 ? Eigen::Vector2d(moment / area) : o;
}

/// The slope g = grad H . m at a wall that the contact condition n . n_w = -cos(theta) asks for
/// (m the wall normal projected on the block's plane, BlockWall), given the slope q along the wall
/// and the side s of the liquid: with n = s (-grad H, 1) / sqrt(1 + g^2 + q^2) the condition reads
///   g - b = s cos(theta) sqrt(1 + b^2) sqrt(1 + g^2 + q^2),  b = n_wd / |n_wt|,
/// a quadratic in g whose root with the sign of s cos(theta) on the left is taken; b at 90 deg.
/// None where the interface would meet the wall steeper than the columns can follow.
std::optional<double> contact_slope(double rise_per_distance, double q, int liquid_side,
                                    double contact_angle) {
  const double b = rise_per_distance;
  const double cos_theta = liquid_side * std::cos(contact_angle);
  if (std::abs(cos_theta) < 1e-12) {
    return b;
  }
  const double c2 = cos_theta * cos_theta * (1.0 + b * b);
  const double leading = 1.0 - c2;
  const double discriminant = b * b - leading * (b * b - c2 * (1.0 + q * q));
  if (!(leading > 0.0) || discriminant < 0.0) {
    return std::nullopt;
  }
  const double root = std::sqrt(discriminant);
  const double g = (b + root) / leading;
  return (g - b) * cos_theta > 0.0 ? g : (b - root) / leading;
}

/// Whether the 3x3 block of columns around `cell` normal to d meets a wall: a closed or cut base
/// (outside the grid box, a base is its mirror image where box faces are mirror planes, as in
/// block_heights, else closed).
bool block_meets_wall(const Field& field, const Eigen::Vector3i& cell, int d) {
  const mesher::CutCellGrid& grid = field.grid;
  for (int o2 = -1; o2 <= 1; ++o2) {
    for (int o1 = -1; o1 <= 1; ++o1) {
      Eigen::Vector3i base = cell;
      base[(d + 1) % 3] += o1;
      base[(d + 2) % 3] += o2;
      if (field.box_faces_mirror) {
        base = mirrored_into_box(grid, base);
      }
      if (!field.open(base) ||
          grid.wall_area[grid.cell_index(base.x(), base.y(), base.z())] > 0.0) {
        return true;
      }
    }
  }
  return false;
}

/// The heights of a block that meets a cut wall (the mirror heights; the callers test that with
/// block_meets_wall before reading any column): the interface on both sides of the wall from the
/// column heights of the fluid side.
///  * A closed column (outside the wall) gets the mirror image of the interface: the height at its
///    reflection across the wall line plus the slope the contact angle imposes there,
///      H(x_o) = H(x_m) + 2 delta g,  x_m = x_o - 2 delta m,  delta = m . (x_o - x_w),
///    g from contact_slope (at 90 deg the rise n_wd / |n_wt| of a sloped wall, 0 on a wall
///    parallel to the columns). With H smooth across the wall, H(x_o) - H(x_m) is its change over
///    2 delta at the wall's slope, to O(delta^3): a second-order form of Afkhami & Bussmann's ghost
///    heights (2008, eq. 9-10), and on a box wall at 90 deg the mirror plane of mirrored_into_box.
///  * An open cut column's height is the mean interface height over the open part of its
///    footprint, off the column's centre by up to half a cell along m; it is replaced by the
///    interface at the centre. Where the interface meets the wall at a slope (40 deg: g = 1.19)
///    that offset is an O(1/h) curvature error: on the exact 40 deg meniscus cap in the cut
///    cylinder the contact-cell curvature is off by 3-6 in small cut cells without it
///    (st_cut_wall_curvature_test).
/// Both read the interface as the quadratic H = a + b x + c y + d x^2 + e x y + f y^2 fitted to
/// the column heights within two cells, each cut column at its footprint centroid, weighted
/// towards the middle column (exact for a quadratic: the heights carry O(h^3) errors, the
/// curvature O(h); a bilinear value is off by ~ H''/8, an O(1) curvature error). The wall of a
/// closed column is that of the open cut cells beside it in the block (faces first, else corners);
/// without a usable wall, without a slope for the angle, or with too few heights for the fit, a
/// height stays missing (the next direction, or the mixed-height fit, then takes over).
bool add_mirror_heights(const Field& field, const Eigen::Vector3i& cell, int d, int liquid_side,
                        double contact_angle, BlockHeights& height) {
  if (!height[4]) {
    return false;
  }
  const mesher::CutCellGrid& grid = field.grid;
  const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
  const double middle = *height[4];
  auto base_of = [&](int o1, int o2) {
    Eigen::Vector3i base = cell;
    base[t1] += o1;
    base[t2] += o2;
    return base;
  };
  // A base outside the grid box reads its mirror image where box faces are mirror planes (as
  // block_heights), else it is closed.
  auto in_box = [&](const Eigen::Vector3i& base) {
    return field.box_faces_mirror ? mirrored_into_box(grid, base) : base;
  };
  auto open = [&](const Eigen::Vector3i& base) { return field.open(in_box(base)); };
  auto cut = [&](const Eigen::Vector3i& base) {
    const Eigen::Vector3i p = in_box(base);
    return field.open(p) && grid.wall_area[grid.cell_index(p.x(), p.y(), p.z())] > 0.0;
  };
  // The heights within two cells, each at its footprint centroid.
  struct Sample {
    Eigen::Vector2d position;
    double height;
  };
  FixedList<Sample, 25> samples;
  for (int o2 = -2; o2 <= 2; ++o2) {
    for (int o1 = -2; o1 <= 2; ++o1) {
      const Eigen::Vector3i base = base_of(o1, o2);
      if (!open(base)) {
        continue;
      }
      const std::optional<double> h =
          std::abs(o1) <= 1 && std::abs(o2) <= 1
              ? height[static_cast<std::size_t>((o1 + 1) + 3 * (o2 + 1))]
              : thread_column_cache(field).height(field, in_box(base), d, liquid_side);
      if (!h) {
        continue;
      }
      Eigen::Vector2d position(o1, o2);
      if (cut(base)) {
        FixedList<Eigen::Vector3i, 8> own;
        own.push_back(base);
        if (const std::optional<BlockWall> wall = block_wall(field, cell, d, middle, own)) {
          position = footprint_centroid(position, *wall);
        }
      }
      samples.push_back({position, *h});
    }
  }
  if (samples.size() < 6) {
    return false;
  }
  // The quadratic fitted once per block, weighted towards the middle column; H and its gradient
  // at x.
  Eigen::Matrix<double, 6, 6> normal_matrix = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  for (const Sample& sample : samples) {
    const double u = sample.position.x(), v = sample.position.y();
    Eigen::Matrix<double, 6, 1> basis;
    basis << 1.0, u, v, u * u, u * v, v * v;
    const double weight = 1.0 / (1.0 + u * u + v * v);
    normal_matrix += weight * basis * basis.transpose();
    rhs += weight * sample.height * basis;
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(normal_matrix);
  if (solver.info() != Eigen::Success || solver.rcond() < 1e-8) {
    return false;
  }
  const Eigen::Matrix<double, 6, 1> coefficient = solver.solve(rhs);
  auto fitted = [&](const Eigen::Vector2d& x) {
    const double u = x.x(), v = x.y();
    return Eigen::Vector3d(coefficient(0) + coefficient(1) * u + coefficient(2) * v +
                               coefficient(3) * u * u + coefficient(4) * u * v +
                               coefficient(5) * v * v,
                           coefficient(1) + 2.0 * coefficient(3) * u + coefficient(4) * v,
                           coefficient(2) + coefficient(4) * u + 2.0 * coefficient(5) * v);
  };
  // The block's entries (the samples above hold its own heights only).
  for (int o2 = -1; o2 <= 1; ++o2) {
    for (int o1 = -1; o1 <= 1; ++o1) {
      const Eigen::Vector3i base = base_of(o1, o2);
      std::optional<double>& entry = height[static_cast<std::size_t>((o1 + 1) + 3 * (o2 + 1))];
      const Eigen::Vector2d x_o(o1, o2);
      if (entry && cut(base)) {
        entry = fitted(x_o)(0);
        continue;
      }
      if (entry || open(base)) {
        continue;
      }
      // The wall beside the closed column: the open cut cells sharing a face with it in the
      // block, else a corner.
      std::optional<BlockWall> wall;
      for (const int distance : {1, 2}) {
        FixedList<Eigen::Vector3i, 8> beside;
        for (int b2 = std::max(o2 - 1, -1); b2 <= std::min(o2 + 1, 1); ++b2) {
          for (int b1 = std::max(o1 - 1, -1); b1 <= std::min(o1 + 1, 1); ++b1) {
            if (std::abs(b1 - o1) + std::abs(b2 - o2) == distance && cut(base_of(b1, b2))) {
              beside.push_back(base_of(b1, b2));
            }
          }
        }
        if (beside.size() > 0) {
          wall = block_wall(field, cell, d, middle, beside);
          break;
        }
      }
      if (!wall) {
        continue;
      }
      const double delta = wall->normal.dot(x_o - wall->point);
      if (!(delta > 0.0)) {
        continue;
      }
      const Eigen::Vector2d x_m = x_o - 2.0 * delta * wall->normal;
      const Eigen::Vector3d mirrored = fitted(x_m);
      const Eigen::Vector2d along_wall(-wall->normal.y(), wall->normal.x());
      const std::optional<double> slope = contact_slope(
          wall->rise_per_distance, along_wall.dot(mirrored.tail<2>()), liquid_side, contact_angle);
      if (slope) {
        entry = mirrored(0) + 2.0 * delta * *slope;
      }
    }
  }
  return true;
}

/// The directions 0, 1, 2 in decreasing order of |normal_d|.
FixedList<int, 3> directions_by_normal(const Eigen::Vector3d& normal) {
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(normal[a]) > std::abs(normal[b]); });
  FixedList<int, 3> out;
  for (const int d : order) {
    out.push_back(d);
  }
  return out;
}

/// The directions whose normal component is at least 0.3 (a steeper interface leaves the
/// columns' reach), in increasing order of |wall_normal_d|.
FixedList<int, 3> directions_along_wall(const Eigen::Vector3d& normal,
                                        const Eigen::Vector3d& wall_normal) {
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(wall_normal[a]) < std::abs(wall_normal[b]); });
  const double largest = normal.cwiseAbs().maxCoeff();
  FixedList<int, 3> out;
  for (const int d : order) {
    if (std::abs(normal[d]) >= 0.3 * largest) {
      out.push_back(d);
    }
  }
  return out;
}

int liquid_side_along(const Eigen::Vector3d& normal, int d) {
  return normal[d] >= 0.0 ? 1 : -1; // liquid on the low side when n_d > 0
}

/// Centroid of the cell's PLIC polygon (cell units from the cell centre) and the polygon area.
Point plic_centroid(const Field& field, const Eigen::Vector3i& cell,
                    const Eigen::Vector3d& normal) {
  const double value = field.c[field.grid.cell_index(cell.x(), cell.y(), cell.z())];
  const std::vector<Eigen::Vector3d> polygon = plane_polygon({normal, plane_alpha(normal, value)});
  double area = 0.0;
  for (std::size_t t = 1; t + 1 < polygon.size(); ++t) {
    area += 0.5 * (polygon[t] - polygon[0]).cross(polygon[t + 1] - polygon[0]).norm();
  }
  return {polygon_centroid(polygon) - Eigen::Vector3d::Constant(0.5), area};
}

/// Number of points farther than half a cell from all the points before them.
int independent_points(const std::vector<Point>& points) {
  int count = 0;
  for (std::size_t j = 0; j < points.size(); ++j) {
    bool depends = false;
    for (std::size_t i = 0; i < j && !depends; ++i) {
      depends = (points[i].position - points[j].position).squaredNorm() < 0.25;
    }
    count += depends ? 0 : 1;
  }
  return count;
}

/// Mixed heights (Popinet 2009, sec. 4): the interface points given by the heights of the 3x3
/// columns in all three directions, fitted by a paraboloid that is pinned to the cell's own PLIC
/// centroid (weight 100 x polygon area); needs nine independent points (Basilisk curvature.h).
std::optional<double> mixed_heights_curvature(const Field& field, const Eigen::Vector3i& cell,
                                              const Eigen::Vector3d& normal) {
  std::vector<Point> points;
  const double largest = normal.cwiseAbs().maxCoeff();
  for (int d = 0; d < 3; ++d) {
    // Columns nearly tangent to the interface average over a steep, curved piece.
    if (std::abs(normal[d]) < 0.5 * largest) {
      continue;
    }
    const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
    const BlockHeights height = block_heights(field, cell, d, liquid_side_along(normal, d));
    for (int o2 = -1; o2 <= 1; ++o2) {
      for (int o1 = -1; o1 <= 1; ++o1) {
        const std::optional<double>& value =
            height[static_cast<std::size_t>((o1 + 1) + 3 * (o2 + 1))];
        // Only crossings inside the 3x3x3 block: a far crossing belongs to another piece.
        if (value && std::abs(*value) <= 1.5) {
          Eigen::Vector3d position = Eigen::Vector3d::Zero();
          position[t1] = o1;
          position[t2] = o2;
          position[d] = *value;
          points.push_back({position, 1.0});
        }
      }
    }
  }
  if (independent_points(points) < 9) {
    return std::nullopt;
  }
  const Point centre = plic_centroid(field, cell, normal);
  points.push_back({centre.position, 100.0 * std::max(centre.weight, 1e-6)});
  return paraboloid_curvature(points, centre.position, normal);
}

/// Last resort: paraboloid through the area-weighted PLIC centroids of the interfacial cells of
/// the 3x3x3 block (5x5x5 if that is too few for six coefficients).
std::optional<double> centroid_fit_curvature(const Field& field, const Eigen::Vector3i& cell,
                                             const Eigen::Vector3d& normal) {
  const Eigen::Vector3d origin = plic_centroid(field, cell, normal).position;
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
          const Point centroid = plic_centroid(field, p, cell_normal(field, p));
          if (centroid.weight > 0.0) {
            centroids.push_back(
                {centroid.position + Eigen::Vector3d(a, b, e), std::max(centroid.weight, 1e-6)});
          }
        }
      }
    }
    if (const std::optional<double> kappa = paraboloid_curvature(centroids, origin, normal)) {
      return kappa;
    }
  }
  return std::nullopt;
}

struct CellCurvature {
  double kappa; ///< 1/cell
  CurvatureMethod method;
};

/// Pass 1: heights along the directions in the order of the normal, else mixed heights. With a
/// contact angle, a block that meets a cut wall takes the mirror heights of the plain columns
/// (add_mirror_heights); in a contact cell on a cut wall the directions most nearly parallel to
/// the wall come first, since the mirror needs the wall across the block. Measured on the exact
/// 40 deg meniscus cap in the cut cylinder (st_cut_wall_curvature_test, R/h = 12 / 24): the mean
/// contact-cell error 7.1e-2 / 8.8e-2 against 0.45 / 0.38 with the contact-plane ghost heights
/// that the other blocks keep (box walls among them).
CellCurvature first_pass_curvature(const Field& field, const Eigen::Vector3i& cell) {
  const Eigen::Vector3d normal = cell_normal(field, cell);
  if (field.plain != nullptr) {
    const std::size_t n = field.grid.cell_index(cell.x(), cell.y(), cell.z());
    const bool on_cut_wall = field.contact->plane(n) != nullptr && field.grid.wall_area[n] > 0.0;
    const FixedList<int, 3> order = on_cut_wall
                                        ? directions_along_wall(normal, field.grid.wall_normal[n])
                                        : directions_by_normal(normal);
    // The mirror heights along d, if the block meets a wall (checked before any column is read).
    auto mirror_heights = [&](int d, int liquid_side) -> std::optional<BlockHeights> {
      if (!block_meets_wall(*field.plain, cell, d)) {
        return std::nullopt;
      }
      BlockHeights height = block_heights(*field.plain, cell, d, liquid_side);
      if (!add_mirror_heights(*field.plain, cell, d, liquid_side, field.contact_angle, height)) {
        return std::nullopt;
      }
      return height;
    };
    for (const int d : order) {
      const int liquid_side = liquid_side_along(normal, d);
      const std::optional<BlockHeights> height = mirror_heights(d, liquid_side);
      if (!height) {
        if (on_cut_wall) {
          continue;
        }
        break; // a block off the wall: the contact model's heights
      }
      if (const std::optional<double> kappa = height_function_curvature(*height, liquid_side)) {
        return {*kappa, CurvatureMethod::height_function};
      }
    }
  }
  for (const int d : directions_by_normal(normal)) {
    const int liquid_side = liquid_side_along(normal, d);
    BlockHeights height = block_heights(field, cell, d, liquid_side);
    if (field.contact == nullptr) {
      if (block_meets_wall(field, cell, d)) {
        add_mirror_heights(field, cell, d, liquid_side, field.contact_angle, height);
      }
    } else {
      add_ghost_heights(field, cell, d, normal, height);
    }
    if (const std::optional<double> kappa = height_function_curvature(height, liquid_side)) {
      return {*kappa, CurvatureMethod::height_function};
    }
  }
  if (const std::optional<double> kappa = mixed_heights_curvature(field, cell, normal)) {
    return {*kappa, CurvatureMethod::mixed_heights};
  }
  return {0.0, CurvatureMethod::none};
}

} // namespace

namespace {

CurvatureField curvature_with(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                              const ContactCells* contact,
                              const CompletedCells* completed = nullptr,
                              double contact_angle = 0.5 * 3.14159265358979323846) {
  if (c.size() != grid.cell_count() || grid.open_volume_fraction.size() != grid.cell_count()) {
    throw std::invalid_argument("curvature: c must have one value per grid cell");
  }
  CurvatureField out;
  out.curvature.assign(grid.cell_count(), 0.0);
  out.method.assign(grid.cell_count(), CurvatureMethod::none);
  const Field plain{grid, c, nullptr, nullptr, next_evaluation(), contact_angle, nullptr, false};
  const Field field{grid,
                    c,
                    contact,
                    completed,
                    next_evaluation(),
                    contact_angle,
                    contact != nullptr ? &plain : nullptr,
                    contact == nullptr};
  const int nx = grid.cells.x(), ny = grid.cells.y(), nz = grid.cells.z();
  auto interfacial = [&](std::size_t n) {
    return grid.open_volume_fraction[n] > 0.0 && c[n] > interface_tolerance &&
           c[n] < 1.0 - interface_tolerance;
  };
  // |kappa| <= 1/h: a curvature radius below a cell is not resolved (Basilisk curvature.h).
  const double kappa_limit = 1.0 / grid.spacing;
  auto store = [&](std::size_t n, double kappa_per_cell, CurvatureMethod method) {
    out.curvature[n] = std::clamp(kappa_per_cell / grid.spacing, -kappa_limit, kappa_limit);
    out.method[n] = method;
  };
  // Pass 1: height functions, else mixed heights.
#pragma omp parallel for collapse(2) schedule(dynamic, 8)
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        if (interfacial(n)) {
          const CellCurvature result = first_pass_curvature(field, Eigen::Vector3i(i, j, k));
          store(n, result.kappa, result.method);
        }
      }
    }
  }
  // Pass 2: the mean of the pass-1 curvatures of the 3x3x3 block, else a centroid fit. Pass 2
  // reads a copy of the pass-1 methods and the curvatures of cells it does not write (no race).
  const std::vector<CurvatureMethod> first_pass = out.method;
#pragma omp parallel for collapse(2) schedule(dynamic, 8)
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        if (!interfacial(n) || first_pass[n] != CurvatureMethod::none) {
          continue;
        }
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
              if (first_pass[m] == CurvatureMethod::height_function ||
                  first_pass[m] == CurvatureMethod::mixed_heights) {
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
        const Eigen::Vector3i cell(i, j, k);
        if (const std::optional<double> kappa =
                centroid_fit_curvature(field, cell, cell_normal(field, cell))) {
          store(n, *kappa, CurvatureMethod::centroid_fit);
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
  // At exactly 90 degrees the mirror image across a wall is the exact ghost (the static-drop,
  // capillary-wave and oscillating-drop validations use it); the ghost heights of the contact
  // plane are the model for other angles.
  if (std::abs(contact_angle - 1.5707963267948966) < 1e-12) {
    return curvature(grid, c);
  }
  const ContactCells contact = find_contact_cells(grid, c, contact_angle);
  const CompletedCells completed = complete_cut_cells(grid, c, contact);
  return curvature_with(grid, c, &contact, &completed, contact_angle);
}

} // namespace sloshkit::vof
