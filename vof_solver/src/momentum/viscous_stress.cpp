// Explicit MAC viscous stress with staircase walls; the discretisation is stated in
// viscous_stress.hpp.

#include "viscous_stress.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sloshkit::vof::detail {

void compute_cell_viscosity(const std::vector<double>& c, const Fluids& fluids,
                            std::vector<double>& viscosity) {
  viscosity.resize(c.size());
  const auto count = static_cast<std::ptrdiff_t>(c.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t n = 0; n < count; ++n) {
    const auto u = static_cast<std::size_t>(n);
    viscosity[u] = fluids.gas_viscosity + (fluids.liquid_viscosity - fluids.gas_viscosity) * c[u];
  }
}

namespace {

Eigen::Vector3i edge_extent(const mesher::CutCellGrid& grid, int axis) {
  return grid.cells + Eigen::Vector3i::Ones() - Eigen::Vector3i::Unit(axis);
}

} // namespace

namespace {

/// Harmonic mean of the viscosities of the (up to four) open cells around each edge along A; the
/// axis is a template parameter so that the neighbour offsets and bounds fold at compile time.
template <int A>
void edge_viscosity_along(const mesher::CutCellGrid& grid, const std::vector<double>& fluidity,
                          std::vector<double>& out) {
  constexpr int b = (A + 1) % 3;
  constexpr int c = (A + 2) % 3;
  const Eigen::Vector3i& cells = grid.cells;
  const std::size_t cell_stride[3] = {1, static_cast<std::size_t>(cells.x()),
                                      static_cast<std::size_t>(cells.x()) *
                                          static_cast<std::size_t>(cells.y())};
  const Eigen::Vector3i extent = edge_extent(grid, A);
  out.resize(static_cast<std::size_t>(extent.prod()));
  const std::size_t sb = cell_stride[b];
  const std::size_t sc = cell_stride[c];
  const double* mu_inverse = fluidity.data();
  double* edge = out.data();
  // Cell (i, j, k) as a linear index `corner`; the four cells of the edge are it minus 0 or 1
  // along b and c, added in the order (-1, -1), (-1, 0), (0, -1), (0, 0). A cell that is closed,
  // outside the grid or has mu = 0 is not counted.
  auto harmonic_mean_at_boundary = [&](const int(&node)[3], std::size_t corner) {
    const bool b_ok[2] = {node[b] - 1 >= 0, node[b] < cells[b]};
    const bool c_ok[2] = {node[c] - 1 >= 0, node[c] < cells[c]};
    double inverse_sum = 0.0;
    int count = 0;
    for (int db = 0; db < 2; ++db) {
      for (int dc = 0; dc < 2; ++dc) {
        if (!b_ok[db] || !c_ok[dc]) {
          continue;
        }
        const std::size_t n = corner - (db == 0 ? sb : 0) - (dc == 0 ? sc : 0);
        if (mu_inverse[n] > 0.0) {
          inverse_sum += mu_inverse[n];
          ++count;
        }
      }
    }
    return count > 0 ? count / inverse_sum : 0.0;
  };
#pragma omp parallel for schedule(static)
  for (int k = 0; k < extent.z(); ++k) {
    for (int j = 0; j < extent.y(); ++j) {
      const int row_node[3] = {0, j, k};
      const std::size_t row_corner = cell_stride[1] * static_cast<std::size_t>(j) +
                                     cell_stride[2] * static_cast<std::size_t>(k);
      const std::size_t row_edge =
          static_cast<std::size_t>(extent.x()) *
          (static_cast<std::size_t>(j) +
           static_cast<std::size_t>(extent.y()) * static_cast<std::size_t>(k));
      // Edges whose four cells are all inside the grid: the interior of the x range when b or c
      // is x, and rows away from the box faces normal to y and z.
      const bool row_inside = (b == 0 || (row_node[b] >= 1 && row_node[b] < cells[b])) &&
                              (c == 0 || (row_node[c] >= 1 && row_node[c] < cells[c]));
      const int first = row_inside ? (A == 0 ? 0 : 1) : extent.x();
      const int end = row_inside ? (A == 0 ? extent.x() : cells.x()) : extent.x();
      auto at_boundary = [&](int i) {
        const int node[3] = {i, j, k};
        edge[row_edge + static_cast<std::size_t>(i)] =
            harmonic_mean_at_boundary(node, row_corner + static_cast<std::size_t>(i));
      };
      for (int i = 0; i < first; ++i) {
        at_boundary(i);
      }
      for (int i = end; i < extent.x(); ++i) {
        at_boundary(i);
      }
      // Inside: the excluded cells hold 1/mu = 0, so adding all four gives the same sum, and with
      // no cell counted the sum is 0 and 0 / (0 + 1) = 0 (no if per edge: the loop
      // vectorises).
      for (int i = first; i < end; ++i) {
        const std::size_t corner = row_corner + static_cast<std::size_t>(i);
        const double f00 = mu_inverse[corner - sb - sc];
        const double f01 = mu_inverse[corner - sb];
        const double f10 = mu_inverse[corner - sc];
        const double f11 = mu_inverse[corner];
        const double inverse_sum = ((f00 + f01) + f10) + f11;
        const double count = static_cast<double>(f00 > 0.0) + static_cast<double>(f01 > 0.0) +
                             static_cast<double>(f10 > 0.0) + static_cast<double>(f11 > 0.0);
        edge[row_edge + static_cast<std::size_t>(i)] =
            count / (inverse_sum + static_cast<double>(count == 0.0));
      }
    }
  }
}

} // namespace

void compute_edge_viscosity(const mesher::CutCellGrid& grid,
                            const std::vector<double>& cell_viscosity,
                            std::vector<double>& fluidity, FaceArray& edge_viscosity) {
  const std::vector<double>& open_volume = grid.open_volume_fraction;
  // 1 / mu of the open cells with mu > 0, else 0 (not counted): one division per cell instead of
  // four per edge, the same values.
  fluidity.resize(cell_viscosity.size());
  const auto cell_count = static_cast<std::ptrdiff_t>(cell_viscosity.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t m = 0; m < cell_count; ++m) {
    const auto n = static_cast<std::size_t>(m);
    fluidity[n] = open_volume[n] > 0.0 && cell_viscosity[n] > 0.0 ? 1.0 / cell_viscosity[n] : 0.0;
  }
  edge_viscosity_along<0>(grid, fluidity, edge_viscosity[0]);
  edge_viscosity_along<1>(grid, fluidity, edge_viscosity[1]);
  edge_viscosity_along<2>(grid, fluidity, edge_viscosity[2]);
}

namespace {

// One shear term mu_edge (du_e/dx_d + du_d/dx_e) of the e-face momentum at the edge between the
// e faces lo and hi = lo + e_d (linear indices, with whether each is open), with the d faces at hi
// of the cells hi - e_e and hi and the edge viscosity at hi.
struct ShearTerm {
  const std::vector<double>& u;
  const std::vector<double>& v;
  const std::vector<double>& edge;
  double h;
  bool no_slip;

  double operator()(std::size_t lo, bool lo_open, std::size_t hi, bool hi_open,
                    std::size_t d_face_hi, std::size_t d_face_hi_left, std::size_t edge_hi) const {
    double due_dxd = 0.0;
    if (lo_open && hi_open) {
      due_dxd = (u[hi] - u[lo]) / h;
    } else if (!no_slip) {
      return 0.0;
    } else if (lo_open) {
      due_dxd = -u[lo] / (0.5 * h);
    } else {
      due_dxd = u[hi] / (0.5 * h);
    }
    const double dud_dxe = (v[d_face_hi] - v[d_face_hi_left]) / h;
    return edge[edge_hi] * (due_dxd + dud_dxe);
  }
};

std::array<std::size_t, 3> strides_of(const Eigen::Vector3i& extent) {
  return {1, static_cast<std::size_t>(extent.x()),
          static_cast<std::size_t>(extent.x()) * static_cast<std::size_t>(extent.y())};
}

} // namespace

void compute_inverse_root_masses(const FaceArray& face_mass, FaceArray& inverse_root_mass) {
  for (std::size_t d = 0; d < 3; ++d) {
    const std::vector<double>& mass = face_mass[d];
    std::vector<double>& out = inverse_root_mass[d];
    out.resize(mass.size());
    const auto count = static_cast<std::ptrdiff_t>(mass.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t m = 0; m < count; ++m) {
      const auto f = static_cast<std::size_t>(m);
      out[f] = mass[f] > 0.0 ? 1.0 / std::sqrt(mass[f]) : 0.0;
    }
  }
}

double compute_viscous_force(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                             const std::vector<double>& cell_viscosity,
                             const FaceArray& edge_viscosity, WallCondition wall,
                             const FaceArray& velocity, const FaceArray& inverse_root_mass,
                             FaceArray& force) {
  // The stresses of viscous_stress.hpp with linear strides (this is a hot loop of the step). An
  // open e face has both cells inside the grid; whether its tangential neighbours along d are
  // inside and open is read from MacGeometry::open_neighbours.
  const double h = grid.spacing;
  const double area = h * h;
  const bool no_slip = wall == WallCondition::no_slip;
  std::array<std::array<std::size_t, 3>, 3> face_stride{};
  std::array<std::array<std::size_t, 3>, 3> edge_stride{};
  for (int d = 0; d < 3; ++d) {
    face_stride[static_cast<std::size_t>(d)] = strides_of(grid.face_extent(d));
    edge_stride[static_cast<std::size_t>(d)] = strides_of(edge_extent(grid, d));
  }
  const std::array<std::size_t, 3> cell_stride = strides_of(grid.cells);
  const std::vector<double>& open_volume = grid.open_volume_fraction;
  auto cell_mu = [&](std::size_t n) -> double {
    return open_volume[n] > 0.0 ? cell_viscosity[n] : 0.0;
  };
  // The row sum R_f of |M^-1/2 C M^-1/2| (viscous_stress.hpp) from the same operands as the
  // force: C_ff = -(2 mu_L + 2 mu_R + the four edge viscosities, each 2x at a no-slip wall and 0 at
  // a free-slip wall) h, and mu h for every open face velocity the stresses of f read (2 mu_c h
  // for the normal neighbours). s = 1 / sqrt(M) is 0 on wall faces, so their (zero) velocities
  // drop out without a test.
  const double wall_factor = no_slip ? 2.0 : 0.0;
  double largest_rate = 0.0;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    std::vector<double>& out = force[ue];
    const std::vector<double>& root = inverse_root_mass[ue];
    out.resize(grid.face_count(e));
    const Eigen::Vector3i n = grid.face_extent(e);
    const std::vector<double>& u = velocity[ue];
    const std::vector<unsigned char>& open = mac.open[ue];
    const std::vector<unsigned char>& neighbours = mac.open_neighbours[ue];
    const std::array<std::size_t, 3>& se = face_stride[ue];
    // The two tangential directions in increasing order, their shear terms and strides.
    const int tangent[2] = {e == 0 ? 1 : 0, e == 2 ? 1 : 2};
    const ShearTerm shear[2] = {
        {u, velocity[static_cast<std::size_t>(tangent[0])],
         edge_viscosity[static_cast<std::size_t>(3 - e - tangent[0])], h, no_slip},
        {u, velocity[static_cast<std::size_t>(tangent[1])],
         edge_viscosity[static_cast<std::size_t>(3 - e - tangent[1])], h, no_slip}};
#pragma omp parallel for schedule(static) reduction(max : largest_rate)
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const auto ui = static_cast<std::size_t>(i);
          const auto uj = static_cast<std::size_t>(j);
          const auto uk = static_cast<std::size_t>(k);
          const std::size_t f = ui + se[1] * uj + se[2] * uk;
          if (!open[f]) {
            out[f] = 0.0;
            continue;
          }
          // Closed faces hold u = 0, so the normal stresses need no open checks.
          const std::size_t right = ui + cell_stride[1] * uj + cell_stride[2] * uk;
          const std::size_t left = right - cell_stride[ue];
          const double uf = u[f];
          double total = 2.0 * cell_mu(right) * (u[f + se[ue]] - uf) / h -
                         2.0 * cell_mu(left) * (uf - u[f - se[ue]]) / h;
          double diagonal = 2.0 * cell_mu(right) + 2.0 * cell_mu(left);
          double neighbours_scaled =
              2.0 * cell_mu(right) * root[f + se[ue]] + 2.0 * cell_mu(left) * root[f - se[ue]];
          for (int t = 0; t < 2; ++t) {
            const int d = tangent[t];
            const auto ud = static_cast<std::size_t>(d);
            const std::array<std::size_t, 3>& sd = face_stride[ud];
            const std::array<std::size_t, 3>& sa = edge_stride[static_cast<std::size_t>(3 - e - d)];
            const std::size_t d_face = ui + sd[1] * uj + sd[2] * uk;
            const std::size_t edge = ui + sa[1] * uj + sa[2] * uk;
            const bool below_open = (neighbours[f] & (1U << (2 * d))) != 0;
            const bool above_open = (neighbours[f] & (1U << (2 * d + 1))) != 0;
            // Edge at the upper side along d (lo = this face) and at the lower side (hi = this
            // face).
            const double upper = shear[t](f, true, f + se[ud], above_open, d_face + sd[ud],
                                          d_face + sd[ud] - sd[ue], edge + sa[ud]);
            const double lower =
                shear[t](f - se[ud], below_open, f, true, d_face, d_face - sd[ue], edge);
            total += upper - lower;
            const double mu_lower = shear[t].edge[edge];
            const double mu_upper = shear[t].edge[edge + sa[ud]];
            diagonal += mu_lower * (below_open ? 1.0 : wall_factor);
            diagonal += mu_upper * (above_open ? 1.0 : wall_factor);
            const std::vector<double>& root_d = inverse_root_mass[ud];
            if (below_open || no_slip) {
              neighbours_scaled += mu_lower * ((below_open ? root[f - se[ud]] : 0.0) +
                                               root_d[d_face] + root_d[d_face - sd[ue]]);
            }
            if (above_open || no_slip) {
              neighbours_scaled +=
                  mu_upper * ((above_open ? root[f + se[ud]] : 0.0) + root_d[d_face + sd[ud]] +
                              root_d[d_face + sd[ud] - sd[ue]]);
            }
          }
          out[f] = total * area;
          largest_rate =
              std::max(largest_rate, root[f] * h * (diagonal * root[f] + neighbours_scaled));
        }
      }
    }
  }
  return largest_rate;
}

} // namespace sloshkit::vof::detail
