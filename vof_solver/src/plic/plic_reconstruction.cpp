// Interface normal and plane of a cell from the 3x3x3 block of volume fractions.
//
// Youngs (1982): n = -grad c, the cell-centre gradient being the mean of the eight vertex
// gradients; per direction d this is the difference of the weighted sums of the planes a_d = -1 and
// a_d = +1, weights 1 (corners), 2 (edges), 4 (face centre). Centred columns (the "C" of MYC):
// summing c along d over three cells gives heights h(o1, o2) of the interface above the block's
// bottom; the plane  sgn x_d = -h_t1 x_t1 - h_t2 x_t2 + const  has the normal (sgn, -dh/dt1,
// -dh/dt2) with centred differences, sgn = +1 where the liquid lies on the low side of d. This is
// exact for planes whose heights all lie inside the block. MYC (Aulisa, Manservisi, Scardovelli &
// Zaleski 2007, JCP 225:2301, sec. 2.2): of the three centred candidates take the one with the
// largest own component |m_dd| (the direction most normal to the interface); if that component
// exceeds the largest component of Youngs' normal the column heights are truncated by the block
// (they make the plane look too axis-aligned) and Youngs' normal is used instead. The plane
// constant then follows from c (plic_plane.cpp).

#include "sloshkit/vof_solver/plic.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace sloshkit::vof {
namespace {

// Stencil offsets are compile-time constants (D is a template parameter, the loops have fixed
// bounds), so every index below folds to a constant: the normal of an interfacial cell is the cost
// of the plane reconstruction in each VOF sweep. The sums are taken in the same order as written,
// so the result does not depend on how the compiler schedules them.

/// Index in the 3x3x3 block of the offset (ox, oy, oz), each in {-1, 0, 1}.
constexpr std::size_t stencil_index(int ox, int oy, int oz) {
  return static_cast<std::size_t>((ox + 1) + 3 * (oy + 1) + 9 * (oz + 1));
}

/// Index of the offset `along` in direction D and (o1, o2) in the directions D + 1, D + 2.
template <int D> constexpr std::size_t oriented_index(int along, int o1, int o2) {
  int o[3] = {0, 0, 0};
  o[D] = along;
  o[(D + 1) % 3] = o1;
  o[(D + 2) % 3] = o2;
  return stencil_index(o[0], o[1], o[2]);
}

/// Youngs' weight of block entry n in direction d: o_d w1 w2 (0 where o_d = 0).
struct YoungsWeights {
  double weight[3][27] = {};
  constexpr YoungsWeights() {
    for (int n = 0; n < 27; ++n) {
      const int o[3] = {n % 3 - 1, (n / 3) % 3 - 1, n / 9 - 1};
      for (int d = 0; d < 3; ++d) {
        const int o1 = o[(d + 1) % 3];
        const int o2 = o[(d + 2) % 3];
        weight[d][n] = o[d] * (2 - (o1 < 0 ? -o1 : o1)) * (2 - (o2 < 0 ? -o2 : o2));
      }
    }
  }
};
constexpr YoungsWeights youngs_weights;

Eigen::Vector3d l1_normalised(const Eigen::Vector3d& m) {
  const double norm = m.lpNorm<1>();
  return norm > 1e-30 ? Eigen::Vector3d(m / norm) : Eigen::Vector3d::Zero();
}

/// Centred-column candidate for heights along D, unit L1 norm.
template <int D> Eigen::Vector3d centred_candidate(const Stencil27& c) {
  // Which side is liquid: the five-cell crosses of the planes a_D = -1 and a_D = +1.
  double low = 0.0, high = 0.0;
  constexpr int cross[5][2] = {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  for (const auto& o : cross) {
    low += c[oriented_index<D>(-1, o[0], o[1])];
    high += c[oriented_index<D>(1, o[0], o[1])];
  }
  auto height = [&c](int o1, int o2) {
    return c[oriented_index<D>(-1, o1, o2)] + c[oriented_index<D>(0, o1, o2)] +
           c[oriented_index<D>(1, o1, o2)];
  };
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  m[D] = low > high ? 1.0 : -1.0;
  m[(D + 1) % 3] = 0.5 * (height(-1, 0) - height(1, 0));
  m[(D + 2) % 3] = 0.5 * (height(0, -1) - height(0, 1));
  return l1_normalised(m);
}

} // namespace

Eigen::Vector3d youngs_normal(const Stencil27& c) {
  // -dc/dx_d: positive where c decreases. Entries with o_d = 0 have weight 0 and subtract +0, which
  // leaves the sum's bits unchanged (c >= 0).
  double m[3] = {0.0, 0.0, 0.0};
  for (std::size_t n = 0; n < 27; ++n) {
    for (int d = 0; d < 3; ++d) {
      m[d] -= youngs_weights.weight[d][n] * c[n];
    }
  }
  return l1_normalised(Eigen::Vector3d(m[0], m[1], m[2]));
}

Eigen::Vector3d mixed_youngs_centred_normal(const Stencil27& c) {
  const std::array<Eigen::Vector3d, 3> candidate = {
      centred_candidate<0>(c), centred_candidate<1>(c), centred_candidate<2>(c)};
  int chosen = 0;
  for (int d = 1; d < 3; ++d) {
    if (std::abs(candidate[static_cast<std::size_t>(d)][d]) >
        std::abs(candidate[static_cast<std::size_t>(chosen)][chosen])) {
      chosen = d;
    }
  }
  const Eigen::Vector3d& centred = candidate[static_cast<std::size_t>(chosen)];
  const Eigen::Vector3d youngs = youngs_normal(c);
  if (youngs.lpNorm<1>() == 0.0) {
    return centred; // no gradient at all: an isolated fragment; any normal keeps the volume
  }
  if (std::abs(centred[chosen]) > youngs.cwiseAbs().maxCoeff()) {
    return youngs;
  }
  return centred;
}

Stencil27 gather_stencil(const mesher::CutCellGrid& grid, const std::vector<double>& c, int i,
                         int j, int k) {
  Stencil27 s{};
  const double centre = c[grid.cell_index(i, j, k)];
  const bool interior = i > 0 && j > 0 && k > 0 && i + 1 < grid.cells.x() &&
                        j + 1 < grid.cells.y() && k + 1 < grid.cells.z();
  for (int e = -1; e <= 1; ++e) {
    for (int b = -1; b <= 1; ++b) {
      for (int a = -1; a <= 1; ++a) {
        const int ii = i + a, jj = j + b, kk = k + e;
        double value = centre;
        if (interior || (ii >= 0 && jj >= 0 && kk >= 0 && ii < grid.cells.x() &&
                         jj < grid.cells.y() && kk < grid.cells.z())) {
          const std::size_t n = grid.cell_index(ii, jj, kk);
          if (grid.open_volume_fraction[n] > 0.0) {
            value = c[n];
          }
        }
        s[static_cast<std::size_t>((a + 1) + 3 * (b + 1) + 9 * (e + 1))] = value;
      }
    }
  }
  return s;
}

InterfacePlane reconstruct_plane(const Stencil27& c) {
  InterfacePlane plane;
  plane.normal = mixed_youngs_centred_normal(c);
  plane.alpha = plane_alpha(plane.normal, c[13]);
  return plane;
}

std::vector<InterfacePlane> reconstruct_interface(const mesher::CutCellGrid& grid,
                                                  const std::vector<double>& c) {
  if (c.size() != grid.cell_count()) {
    throw std::invalid_argument("reconstruct_interface: c must have one value per grid cell");
  }
  std::vector<InterfacePlane> planes(grid.cell_count(),
                                     InterfacePlane{Eigen::Vector3d::Zero(), 0.0});
  const int nx = grid.cells.x(), ny = grid.cells.y(), nz = grid.cells.z();
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        if (grid.open_volume_fraction[n] > 0.0 && c[n] > interface_tolerance &&
            c[n] < 1.0 - interface_tolerance) {
          planes[n] = reconstruct_plane(gather_stencil(grid, c, i, j, k));
        }
      }
    }
  }
  return planes;
}

} // namespace sloshkit::vof
