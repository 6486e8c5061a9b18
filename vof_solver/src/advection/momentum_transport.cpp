// Mass-momentum consistent face-momentum transport; the scheme is stated in momentum_transport.hpp.
// Indexing is by linear strides (the hot loop of the step); a staggered face is always evaluated
// by the same expression from both sides, so the interior fluxes cancel exactly.

#include "momentum_transport.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>

namespace sloshkit::vof::detail {
namespace {

// van Leer's limited slope (harmonic mean of the one-sided differences, 0 at extrema).
double van_leer_slope(double backward, double forward) {
  if (backward * forward <= 0.0) {
    return 0.0;
  }
  return 2.0 * backward * forward / (backward + forward);
}

using Index = std::ptrdiff_t;

// The e faces of one sweep along d, as raw arrays: the velocity, the open flags of each face's
// neighbours along d (MacGeometry::open_neighbours) and the index step along d. Faces outside the
// array count as closed, and closed faces carry u = 0.
struct Line {
  const double* velocity;
  const unsigned char* neighbours;
  Index stride;
  unsigned char lower_bit; ///< the neighbour along -d is open
  unsigned char upper_bit; ///< the neighbour along +d is open

  bool lower_open(Index f) const { return (neighbours[f] & lower_bit) != 0; }
  bool upper_open(Index f) const { return (neighbours[f] & upper_bit) != 0; }
  // Momentum flux for the mass flux `mass` through the staggered face on the downwind side of the
  // open face `upwind` (along +d when `forward`): van Leer limited upwind value.
  double upwind_flux(Index upwind, bool forward, double mass) const {
    const double uc = velocity[upwind];
    const double above = upper_open(upwind) ? velocity[upwind + stride] : 0.0;
    const double below = lower_open(upwind) ? velocity[upwind - stride] : 0.0;
    const double ud = forward ? above : below;
    const double uu = forward ? below : above;
    return mass * (uc + 0.5 * van_leer_slope(uc - uu, ud - uc));
  }
  // Momentum flux through the upper staggered face (along d) of the open face f; a wall half cell
  // upwind carries nothing.
  double plus_flux(Index f, double mass) const {
    if (mass >= 0.0) {
      return upwind_flux(f, true, mass);
    }
    return upper_open(f) ? upwind_flux(f + stride, false, mass) : 0.0;
  }
  // The same through the lower staggered face of the open face f whose neighbour along -d is
  // closed (or outside the grid).
  double minus_flux_from_wall(Index f, double mass) const {
    return mass >= 0.0 ? 0.0 : upwind_flux(f, false, mass);
  }
};

// Staggered mass fluxes through the lower (minus) and upper (plus) staggered faces along d of the
// e face f = (i, j, k). Along = (d == e): the staggered faces lie between the cell-face fluxes
// Phi at f - e_d, f, f + e_d; otherwise they are the means of the two d faces of the cells
// f - e_e and f at their lower and upper sides.
struct StaggeredMass {
  const double* mass_flux;
  Index face_stride_d; ///< e-face index step along d (used when along)
  Index flux_stride_y; ///< flux (d-face) index steps along y, z, d and e
  Index flux_stride_z;
  Index flux_stride_d;
  Index flux_stride_e;
  bool along;

  void operator()(int i, int j, int k, Index f, double& minus_mass, double& plus_mass) const {
    if (along) {
      minus_mass = 0.5 * (mass_flux[f - face_stride_d] + mass_flux[f]);
      plus_mass = 0.5 * (mass_flux[f] + mass_flux[f + face_stride_d]);
    } else {
      const Index lower = i + flux_stride_y * j + flux_stride_z * k;
      const Index left = lower - flux_stride_e;
      const Index up = flux_stride_d;
      minus_mass = 0.5 * (mass_flux[left] + mass_flux[lower]);
      plus_mass = 0.5 * (mass_flux[left + up] + mass_flux[lower + up]);
    }
  }
};

/// The buffers and inputs of one sweep, shared by its three components.
struct SweepData {
  const mesher::CutCellGrid& grid;
  const MacGeometry& mac;
  const std::vector<double>& mass_flux;
  const FaceArray& mass_before;
  const FaceArray& mass_after;
  const FaceArray& velocity_step_start;
  const FaceArray& velocity;
  FaceArray& out;
  double* plus_flux;      ///< momentum flux through each e face's upper staggered face along d
  double* plus_mass_flux; ///< the staggered mass flux through it
};

/// The sweep along D of the E-face momentum; the momentum handed to the walls is added to `total`.
/// D and E are template parameters so that the
/// direction logic (which index is the coordinate along D, whether the staggered faces lie along
/// E) folds at compile time: this is the hottest loop of the step.
template <int D, int E> void transport_component(SweepData& data, WallExchange& total) {
  const mesher::CutCellGrid& grid = data.grid;
  const double h = grid.spacing;
  const Eigen::Vector3i flux_extent = grid.face_extent(D);
  const Index flux_stride[3] = {1, flux_extent.x(),
                                static_cast<Index>(flux_extent.x()) * flux_extent.y()};
  const Eigen::Vector3i n = grid.face_extent(E);
  const Index stride[3] = {1, n.x(), static_cast<Index>(n.x()) * n.y()};
  const Line line{data.velocity[E].data(), data.mac.open_neighbours[E].data(), stride[D],
                  static_cast<unsigned char>(1U << (2 * D)),
                  static_cast<unsigned char>(1U << (2 * D + 1))};
  const StaggeredMass staggered_masses{
      data.mass_flux.data(), stride[D],      flux_stride[1], flux_stride[2],
      flux_stride[D],        flux_stride[E], D == E};
  const unsigned char* const open = data.mac.open[E].data();
  data.out[E].resize(data.velocity[E].size());
  double* const out = data.out[E].data();
  double* const plus_flux = data.plus_flux;
  double* const plus_mass_flux = data.plus_mass_flux;
  std::vector<WallExchange> slab(static_cast<std::size_t>(n.z()));
  const double* const u = data.velocity[E].data();
  const double* const u0 = data.velocity_step_start[E].data();
  const double* const before = data.mass_before[E].data();
  const double* const after = data.mass_after[E].data();
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        const Index row = stride[1] * j + stride[2] * k;
        for (int i = 0; i < n.x(); ++i) {
          const Index f = row + i;
          if (!open[f]) {
            continue;
          }
          double minus_mass = 0.0;
          double plus_mass = 0.0;
          staggered_masses(i, j, k, f, minus_mass, plus_mass);
          plus_flux[f] = line.plus_flux(f, plus_mass);
          plus_mass_flux[f] = plus_mass;
        }
      }
    }
#pragma omp for schedule(static)
    for (int k = 0; k < n.z(); ++k) {
      WallExchange& wall = slab[static_cast<std::size_t>(k)];
      for (int j = 0; j < n.y(); ++j) {
        const Index row = stride[1] * j + stride[2] * k;
        for (int i = 0; i < n.x(); ++i) {
          const Index f = row + i;
          if (!open[f]) {
            out[f] = 0.0;
            continue;
          }
          // The lower staggered face of f is the upper one of the e face below along d: if that
          // face is open, its mass and momentum fluxes are already known (same operands).
          const double plus_mass = plus_mass_flux[f];
          const double plus = plus_flux[f];
          const bool below_open = line.lower_open(f);
          double minus_mass = 0.0;
          double minus = 0.0;
          if (below_open) {
            minus_mass = plus_mass_flux[f - stride[D]];
            minus = plus_flux[f - stride[D]];
          } else {
            double unused_plus_mass = 0.0;
            staggered_masses(i, j, k, f, minus_mass, unused_plus_mass);
            minus = line.minus_flux_from_wall(f, minus_mass);
          }
          const double source = after[f] - before[f] - (minus_mass - plus_mass);
          const double momentum = before[f] * u[f] - (plus - minus) + source * u0[f];
          out[f] = momentum / after[f];
          // Momentum crossing into wall half cells leaves the fluid's unknowns.
          const bool plus_wall = plus != 0.0 && !line.upper_open(f);
          const bool minus_wall = minus != 0.0 && !below_open;
          if (plus_wall || minus_wall) {
            const Eigen::Vector3d x = face_centre(grid, E, i, j, k);
            const Eigen::Vector3d half = 0.5 * h * Eigen::Vector3d::Unit(D);
            const Eigen::Vector3d unit = Eigen::Vector3d::Unit(E);
            if (plus_wall) {
              wall.momentum[E] += plus;
              wall.angular_momentum += (x + half).cross(plus * unit);
            }
            if (minus_wall) {
              wall.momentum[E] -= minus;
              wall.angular_momentum -= (x - half).cross(minus * unit);
            }
          }
        }
      }
    }
  }
  for (const WallExchange& part : slab) {
    total.momentum += part.momentum;
    total.angular_momentum += part.angular_momentum;
  }
}

/// The three components of the sweep along D, in the order E = 0, 1, 2.
template <int D> WallExchange transport_sweep(SweepData& data) {
  WallExchange total;
  transport_component<D, 0>(data, total);
  transport_component<D, 1>(data, total);
  transport_component<D, 2>(data, total);
  return total;
}

} // namespace

WallExchange transport_momentum_sweep(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                      int sweep_direction, const std::vector<double>& mass_flux,
                                      const FaceArray& mass_before, const FaceArray& mass_after,
                                      const FaceArray& velocity_step_start, FaceArray& velocity,
                                      FaceArray& scratch) {
  // The momentum flux through the upper staggered face (along d) of each open e face, and its
  // mass flux: the lower flux of the next face along d is the same expression with the same
  // operands, so it is taken from here instead of being evaluated a second time (same bits). Left
  // uninitialised (only open faces are written and read), so no fill per sweep.
  std::size_t largest_face_count = 0;
  for (int e = 0; e < 3; ++e) {
    largest_face_count = std::max(largest_face_count, grid.face_count(e));
  }
  const std::unique_ptr<double[]> plus_flux(new double[largest_face_count]);
  const std::unique_ptr<double[]> plus_mass_flux(new double[largest_face_count]);
  SweepData data{
      grid,     mac,     mass_flux,       mass_before,         mass_after, velocity_step_start,
      velocity, scratch, plus_flux.get(), plus_mass_flux.get()};
  WallExchange total;
  switch (sweep_direction) {
  case 0:
    total = transport_sweep<0>(data);
    break;
  case 1:
    total = transport_sweep<1>(data);
    break;
  default:
    total = transport_sweep<2>(data);
    break;
  }
  for (int e = 0; e < 3; ++e) {
    velocity[static_cast<std::size_t>(e)].swap(scratch[static_cast<std::size_t>(e)]);
  }
  return total;
}

} // namespace sloshkit::vof::detail
