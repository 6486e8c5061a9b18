// Direction-split geometric VOF advection, Weymouth & Yue 2010 (JCP 229:2853, sec. 2.2-2.3, eq.
// 11), on the FAVOR cut-cell grid. One sweep along d, for a cell of open volume V = a_v h^3:
//   c^{s+1} = c^s + [F(lower face) - F(upper face) + c_c (Q(upper) - Q(lower))] / V
// Q = a_f h^2 u dt is the volume crossing a face (+ along +d), F the liquid part of it.
//
// Liquid flux (Lagrangian-free "donor slab"): the volume |Q| leaves the upwind (donor) cell through
// a slab of thickness tau = |u| dt / h next to the face; F = Q f, f the fraction of that slab below
// the donor's PLIC plane (exact plane/box volume, plic_plane.cpp). In uncut cells the slabs of the
// two faces of a donor are disjoint (tau <= 1/2), so a donor can never lose more liquid or gas than
// it holds. A cut cell's plane is fitted in the whole cube (its c is per open volume), which breaks
// that geometric argument; there the donor's liquid (and gas) outflow through its two faces is
// scaled down to what it holds, c V (and (1 - c) V). The scaling is computed per face from the
// donor's data only, is inactive in uncut cells up to round-off, and moves liquid between cells
// without creating or destroying any.
//
// Boundedness (W&Y sec. 2.3): with c_c = 1 the update is that of the gas fraction 1 - c by its own
// fluxes; with c_c = 0 that of c; either way the phase being transported cannot go negative (see
// above) and the other cannot exceed the free volume when the volume entering the cell is at most
// V / 2 -- hence the per-sweep CFL limit max(Q_in, Q_out) <= V / 2. c_c, taken from c at the start
// of the step, stays fixed over the three sweeps so that their dilation terms add up to
// c_c * sum_faces Q = 0 for a discretely solenoidal velocity: the liquid volume is conserved to
// round-off.
//
// Small cells (SweepMerging, vof_advection.hpp): in sweep d a group of linked cells along d is
// updated as one cell of volume V_G. The donor limit above is applied to the group (its holdings
// c_G V_G, c_G the volume-weighted mean at the sweep start, and the outflows through its two end
// faces); after the cell update the liquid fluxes through the group's inner faces are corrected
// so that every member holds c_G. That is the update of one cell of volume V_G, so the
// boundedness argument holds with V_G in place of V, and the per-sweep limit becomes
// max(Q_in, Q_out) <= V_G / 2 over the end faces (plus |u| dt / h <= 1/2 on every face, which keeps
// each donor slab inside its cell). Everything stays a face flux: conservation is unaffected.
//
// Threads: fluxes are computed per face and cells updated from their own two faces, so the result
// does not depend on the number of threads.

#include "sloshkit/vof_solver/vof_advection.hpp"

#include "deterministic_sum.hpp"
#include "vof_sweep.hpp"

#include "sloshkit/vof_solver/plic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sloshkit::vof {
namespace {

constexpr double courant_limit = 0.5;
/// Guards a division by a liquid outflow that can be 0 (m^3; far below any real flux).
constexpr double tiny_volume = 1e-300;
/// Below this many cells a sweep runs on one thread: thread start-up and barriers would cost more
/// than the work.
constexpr std::size_t parallel_threshold = 16384;
/// The same for a whole sweep (plane reconstruction, fluxes, update in one parallel region): the
/// interface planes make its work several hundred instructions per cell, so one region pays for
/// its start-up and barriers on far smaller grids (the 6 mm SPICEsat tank, 9720 cells).
constexpr std::size_t sweep_parallel_threshold = 2048;

void check_direction(int direction, const char* who) {
  if (direction < 0 || direction > 2) {
    throw std::invalid_argument(std::string(who) + ": direction must be 0, 1 or 2");
  }
}

bool interfacial(double c) {
  return c > interface_tolerance && c < 1.0 - interface_tolerance;
}

/// Liquid fraction of the slab of thickness tau (cell units) next to the donor's face on `side`
/// (+1: upper face, -1: lower face).
double slab_fraction(const InterfacePlane& plane, double c_donor, int direction, int side,
                     double tau) {
  if (!interfacial(c_donor)) {
    return c_donor; // pure cell: uniform
  }
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  size[direction] = tau;
  lower[direction] = side > 0 ? 1.0 - tau : 0.0;
  return box_liquid_fraction(plane, lower, size);
}

/// An interface plane without default initialisation (see SweepContext::planes).
struct RawPlane {
  double normal[3];
  double alpha;
};

struct SweepContext {
  const mesher::CutCellGrid& grid;
  int direction;
  const std::vector<double>& velocity;
  double dt;
  const std::vector<double>& c;
  std::unique_ptr<double[]> volume_flux; // Q per face, m^3
  /// PLIC planes, written and read only for interfacial cells (left uninitialised elsewhere: the
  /// array is as large as the grid and filling it would cost more than the reconstruction).
  std::unique_ptr<RawPlane[]> planes;
  /// Merged groups along the sweep direction (null: none) and their c_G at the sweep start.
  const std::vector<SweepMerging::Group>* groups = nullptr;
  const std::vector<std::int32_t>* group_of_cell = nullptr;
  std::vector<double> group_c;
};

std::size_t cell_stride(const mesher::CutCellGrid& grid, int d) {
  const auto cx = static_cast<std::size_t>(grid.cells.x());
  return d == 0 ? 1 : d == 1 ? cx : cx * static_cast<std::size_t>(grid.cells.y());
}

Eigen::Vector3i cell_position(const mesher::CutCellGrid& grid, std::size_t n) {
  const auto cx = static_cast<std::size_t>(grid.cells.x());
  const auto cy = static_cast<std::size_t>(grid.cells.y());
  return Eigen::Vector3i(static_cast<int>(n % cx), static_cast<int>((n / cx) % cy),
                         static_cast<int>(n / (cx * cy)));
}

/// Geometric liquid outflow of cell `cell` (grid indices) through its face on `side`, if the flow
/// leaves the cell there; 0 otherwise.
double geometric_outflow(const SweepContext& s, const Eigen::Vector3i& cell, int side) {
  Eigen::Vector3i face = cell;
  if (side > 0) {
    face[s.direction] += 1;
  }
  const std::size_t f = s.grid.face_index(s.direction, face.x(), face.y(), face.z());
  const double q = s.volume_flux[f];
  if (q * side <= 0.0) {
    return 0.0;
  }
  const std::size_t n = s.grid.cell_index(cell.x(), cell.y(), cell.z());
  const double tau = std::min(1.0, std::abs(s.velocity[f]) * s.dt / s.grid.spacing);
  const RawPlane& raw = s.planes[n];
  const InterfacePlane plane{Eigen::Vector3d(raw.normal[0], raw.normal[1], raw.normal[2]),
                             raw.alpha};
  return std::abs(q) * slab_fraction(plane, s.c[n], s.direction, side, tau);
}

/// The donor limit applied to a liquid outflow `mine` through one face with volume `q_mine`, the
/// donor (cell or group) also losing `other` liquid and `q_other_out` volume through its other
/// face, holding `liquid_held` and `gas_held`: the outflows are scaled down to what it holds.
double limit_outflow(double mine, double q_mine, double other, double q_other_out,
                     double liquid_held, double gas_held) {
  double liquid = mine;
  if (mine + other > liquid_held) {
    // (A holding that is negative by round-off gives no outflow, not 0 / 0; the same for gas.)
    liquid = mine * std::max(liquid_held, 0.0) / std::max(mine + other, tiny_volume);
  } else {
    const double gas_out = (q_mine - mine) + (q_other_out - other);
    if (gas_out > gas_held) {
      liquid = q_mine - (q_mine - mine) * std::max(gas_held, 0.0) / std::max(gas_out, tiny_volume);
    }
  }
  return std::clamp(liquid, 0.0, q_mine);
}

/// Liquid outflow of cell n (position x) through its face on `side` if the flow leaves it there.
double cell_outflow(const SweepContext& s, std::size_t n, const Eigen::Vector3i& x, int side) {
  if (!interfacial(s.c[n])) {
    Eigen::Vector3i face = x;
    if (side > 0) {
      face[s.direction] += 1;
    }
    const double q = s.volume_flux[s.grid.face_index(s.direction, face.x(), face.y(), face.z())];
    return q * side > 0.0 ? std::abs(q) * s.c[n] : 0.0;
  }
  return geometric_outflow(s, x, side);
}

/// Liquid volume through face f whose donor n is a member of merged group g (see the file
/// comment): inner faces get a provisional c_G Q (corrected after the update), end faces the
/// donor's outflow limited by the group's holdings.
double merged_face_liquid_flux(const SweepContext& s, std::size_t f, std::size_t n, std::size_t g,
                               int side) {
  const SweepMerging::Group& group = (*s.groups)[g];
  const std::size_t stride = cell_stride(s.grid, s.direction);
  const std::size_t upper_face = group.lower_face + static_cast<std::size_t>(group.count) * stride;
  const double q = s.volume_flux[f];
  const double c_group = s.group_c[g];
  const bool end_face = (side < 0 && f == group.lower_face) || (side > 0 && f == upper_face);
  if (!end_face) {
    return q * c_group;
  }
  const std::size_t other_cell =
      side > 0 ? group.first : group.first + static_cast<std::size_t>(group.count - 1) * stride;
  const double q_other = s.volume_flux[side > 0 ? group.lower_face : upper_face];
  const double mine = cell_outflow(s, n, cell_position(s.grid, n), side);
  const double other = cell_outflow(s, other_cell, cell_position(s.grid, other_cell), -side);
  const double q_other_out = q_other * (-side) > 0.0 ? std::abs(q_other) : 0.0;
  return side * limit_outflow(mine, std::abs(q), other, q_other_out, c_group * group.open_volume,
                              (1.0 - c_group) * group.open_volume);
}

/// Liquid volume through face `face` (+ along +d), from its donor cell.
double face_liquid_flux(const SweepContext& s, const Eigen::Vector3i& face) {
  const std::size_t f = s.grid.face_index(s.direction, face.x(), face.y(), face.z());
  const double q = s.volume_flux[f];
  if (q == 0.0) {
    return 0.0;
  }
  const int side = q > 0.0 ? 1 : -1; // side of the donor on which this face lies
  Eigen::Vector3i donor = face;
  if (side > 0) {
    donor[s.direction] -= 1;
  }
  const std::size_t n = s.grid.cell_index(donor.x(), donor.y(), donor.z());
  if (s.group_of_cell != nullptr && (*s.group_of_cell)[n] >= 0) {
    return merged_face_liquid_flux(s, f, n, static_cast<std::size_t>((*s.group_of_cell)[n]), side);
  }
  if (!interfacial(s.c[n])) {
    // Uniform donor: F = c Q; its outflow c Q_out <= c V cannot exceed what it holds.
    return q * s.c[n];
  }
  const double mine = geometric_outflow(s, donor, side);
  const double other = geometric_outflow(s, donor, -side);
  Eigen::Vector3i other_face = donor;
  if (side < 0) {
    other_face[s.direction] += 1;
  }
  const double q_other =
      s.volume_flux[s.grid.face_index(s.direction, other_face.x(), other_face.y(), other_face.z())];
  const double q_mine = std::abs(q);
  const double q_other_out = q_other * (-side) > 0.0 ? std::abs(q_other) : 0.0;
  const double open_volume = s.grid.open_volume_fraction[n] * s.grid.cell_volume();
  return side * limit_outflow(mine, q_mine, other, q_other_out, s.c[n] * open_volume,
                              (1.0 - s.c[n]) * open_volume);
}

void check_sizes(const mesher::CutCellGrid& grid, int direction,
                 const std::vector<double>& face_velocity_d, const std::vector<double>& c,
                 const char* who) {
  check_direction(direction, who);
  if (face_velocity_d.size() != grid.face_count(direction)) {
    throw std::invalid_argument(std::string(who) +
                                ": face velocity must have grid.face_count(direction) entries");
  }
  if (c.size() != grid.cell_count() || grid.open_volume_fraction.size() != grid.cell_count()) {
    throw std::invalid_argument(std::string(who) + ": c must have one value per grid cell");
  }
  if (grid.open_area_fraction[static_cast<std::size_t>(direction)].size() !=
      grid.face_count(direction)) {
    throw std::invalid_argument(std::string(who) + ": grid open_area_fraction has the wrong size");
  }
}

/// max over open cells (or merged groups) of max(Q_in, Q_out) / V for one direction, with
/// Q = a_f h^2 u_f dt computed on the fly from the face velocity (area_dt = h^2 dt); throws on flow
/// through the domain boundary or into closed cells. Linear strides: this runs six times a step.
double sweep_courant_number(const mesher::CutCellGrid& grid, int d,
                            const std::vector<double>& face_velocity_d, double area_dt,
                            const SweepMerging* merging) {
  const std::vector<double>& aperture = grid.open_area_fraction[static_cast<std::size_t>(d)];
  auto flux = [&](std::size_t f) { return aperture[f] * area_dt * face_velocity_d[f]; };
  // The two boundary layers of faces normal to d (serial: O(n^2) faces).
  const Eigen::Vector3i faces = grid.face_extent(d);
  const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
  int boundary_flow = 0;
  for (const int along : {0, grid.cells[d]}) {
    for (int b = 0; b < faces[t2]; ++b) {
      for (int a = 0; a < faces[t1]; ++a) {
        Eigen::Vector3i f;
        f[d] = along;
        f[t1] = a;
        f[t2] = b;
        if (flux(grid.face_index(d, f.x(), f.y(), f.z())) != 0.0) {
          ++boundary_flow;
        }
      }
    }
  }
  if (boundary_flow > 0) {
    throw std::invalid_argument("vof advection: " + std::to_string(boundary_flow) +
                                " faces on the grid boundary carry flow; the domain must be closed "
                                "(zero normal velocity or zero open area there)");
  }
  const int cx = grid.cells.x(), cy = grid.cells.y(), cz = grid.cells.z();
  const std::size_t stride = cell_stride(grid, d); // also the face stride along d
  const std::vector<std::int32_t>* group_of_cell =
      merging != nullptr && !merging->group_of_cell[static_cast<std::size_t>(d)].empty()
          ? &merging->group_of_cell[static_cast<std::size_t>(d)]
          : nullptr;
  const double cell_volume = grid.cell_volume();
  double worst = 0.0;
  int closed_with_flow = 0;
#pragma omp parallel for collapse(2) schedule(static) reduction(max : worst) if (grid.cell_count() >= parallel_threshold)                      \
    reduction(+ : closed_with_flow)
  for (int k = 0; k < cz; ++k) {
    for (int j = 0; j < cy; ++j) {
      const std::size_t cell_start = grid.cell_index(0, j, k);
      const std::size_t face_start = grid.face_index(d, 0, j, k);
      for (int i = 0; i < cx; ++i) {
        const std::size_t n = cell_start + static_cast<std::size_t>(i);
        const std::size_t f = face_start + static_cast<std::size_t>(i);
        const double q_low = flux(f);
        const double q_high = flux(f + stride);
        if (q_low == 0.0 && q_high == 0.0) {
          continue;
        }
        if (group_of_cell != nullptr && (*group_of_cell)[n] >= 0) {
          continue; // counted with its group below
        }
        const double q_in = std::max(q_low, 0.0) + std::max(-q_high, 0.0);
        const double q_out = std::max(-q_low, 0.0) + std::max(q_high, 0.0);
        const double open_volume = grid.open_volume_fraction[n] * cell_volume;
        if (open_volume > 0.0) {
          worst = std::max(worst, std::max(q_in, q_out) / open_volume);
        } else {
          ++closed_with_flow;
        }
      }
    }
  }
  if (closed_with_flow > 0) {
    throw std::invalid_argument("vof advection: " + std::to_string(closed_with_flow) +
                                " closed cells (open volume 0) have flow through their faces");
  }
  if (group_of_cell != nullptr) {
    // Groups: the end faces against V_G; every open face: |u| dt / h.
    for (const SweepMerging::Group& group : merging->groups[static_cast<std::size_t>(d)]) {
      const double q_low = flux(group.lower_face);
      const double q_high = flux(group.lower_face + static_cast<std::size_t>(group.count) * stride);
      const double q_in = std::max(q_low, 0.0) + std::max(-q_high, 0.0);
      const double q_out = std::max(-q_low, 0.0) + std::max(q_high, 0.0);
      worst = std::max(worst, std::max(q_in, q_out) / group.open_volume);
    }
    const auto face_count = static_cast<std::ptrdiff_t>(face_velocity_d.size());
#pragma omp parallel for schedule(static)                                                          \
    reduction(max                                                                                  \
              : worst) if (grid.cell_count() >= parallel_threshold)
    for (std::ptrdiff_t m = 0; m < face_count; ++m) {
      const auto f = static_cast<std::size_t>(m);
      const double q = flux(f);
      if (q != 0.0) {
        worst = std::max(worst, std::abs(q) / (aperture[f] * cell_volume));
      }
    }
  }
  return worst;
}

/// Q = a_f h^2 u dt on every face normal to d, m^3 (not zero-filled first: every entry is written).
std::unique_ptr<double[]> face_volume_flux(const mesher::CutCellGrid& grid, int d,
                                           const std::vector<double>& face_velocity_d, double dt) {
  const std::vector<double>& aperture = grid.open_area_fraction[static_cast<std::size_t>(d)];
  const double area_dt = grid.spacing * grid.spacing * dt;
  std::unique_ptr<double[]> q(new double[face_velocity_d.size()]);
  const long count = static_cast<long>(face_velocity_d.size());
#pragma omp parallel for schedule(static) if (face_velocity_d.size() >= parallel_threshold)
  for (long f = 0; f < count; ++f) {
    const std::size_t uf = static_cast<std::size_t>(f);
    q[uf] = aperture[uf] * area_dt * face_velocity_d[uf];
  }
  return q;
}

} // namespace

SweepMerging make_sweep_merging(const mesher::CutCellGrid& grid, double min_open_fraction) {
  if (!(min_open_fraction >= 0.0 && min_open_fraction < 1.0)) {
    throw std::invalid_argument("make_sweep_merging: min_open_fraction must be in [0, 1)");
  }
  if (grid.open_volume_fraction.size() != grid.cell_count()) {
    throw std::invalid_argument("make_sweep_merging: the grid needs one open fraction per cell");
  }
  SweepMerging merging;
  merging.min_open_fraction = min_open_fraction;
  if (min_open_fraction == 0.0) {
    return merging;
  }
  const std::vector<double>& volume = grid.open_volume_fraction;
  auto big = [&](std::size_t n) { return volume[n] >= min_open_fraction; };
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const std::vector<double>& aperture = grid.open_area_fraction[ud];
    const std::size_t stride = cell_stride(grid, d);
    merging.group_of_cell[ud].assign(grid.cell_count(), -1);
    for (int k = 0; k < grid.cells.z(); ++k) {
      for (int j = 0; j < grid.cells.y(); ++j) {
        for (int i = 0; i < grid.cells.x(); ++i) {
          const std::size_t n = grid.cell_index(i, j, k);
          if (!(volume[n] > 0.0) || big(n)) {
            continue;
          }
          const int along = Eigen::Vector3i(i, j, k)[d];
          SweepMerging::SmallCell small;
          small.cell = n;
          small.lower_face = grid.face_index(d, i, j, k);
          if (along > 0 && big(n - stride)) {
            small.aperture_low = aperture[small.lower_face];
          }
          if (along + 1 < grid.cells[d] && big(n + stride)) {
            small.aperture_high = aperture[small.lower_face + stride];
          }
          if (small.aperture_low > 0.0 || small.aperture_high > 0.0) {
            merging.small_cells[ud].push_back(small);
          }
        }
      }
    }
  }
  // Preferred master of each small cell: the candidate across the largest aperture (first found on
  // ties, in direction order then lower before upper).
  std::vector<double> best(grid.cell_count(), 0.0);
  std::vector<std::size_t> master(grid.cell_count(), 0);
  std::vector<std::size_t> order;
  for (int d = 0; d < 3; ++d) {
    const std::size_t stride = cell_stride(grid, d);
    for (const SweepMerging::SmallCell& small : merging.small_cells[static_cast<std::size_t>(d)]) {
      if (best[small.cell] == 0.0) {
        order.push_back(small.cell);
      }
      if (small.aperture_low > best[small.cell]) {
        best[small.cell] = small.aperture_low;
        master[small.cell] = small.cell - stride;
      }
      if (small.aperture_high > best[small.cell]) {
        best[small.cell] = small.aperture_high;
        master[small.cell] = small.cell + stride;
      }
    }
  }
  std::sort(order.begin(), order.end());
  for (std::size_t n : order) {
    merging.preferred_master.push_back({n, master[n]});
  }
  return merging;
}

void update_sweep_merging(const mesher::CutCellGrid& grid,
                          std::vector<double>& c_cell_centred_indicator, SweepMerging& merging) {
  if (c_cell_centred_indicator.size() != grid.cell_count()) {
    throw std::invalid_argument("update_sweep_merging: need one indicator value per cell");
  }
  for (const std::array<std::size_t, 2>& pair : merging.preferred_master) {
    c_cell_centred_indicator[pair[0]] = c_cell_centred_indicator[pair[1]];
  }
  const std::vector<double>& volume = grid.open_volume_fraction;
  const double cell_volume = grid.cell_volume();
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    std::vector<SweepMerging::Group>& groups = merging.groups[ud];
    std::vector<std::int32_t>& group_of_cell = merging.group_of_cell[ud];
    if (group_of_cell.empty()) {
      continue; // no merging
    }
    if (group_of_cell.size() != grid.cell_count()) {
      throw std::invalid_argument("update_sweep_merging: the merging was made for another grid");
    }
    const std::size_t stride = cell_stride(grid, d);
    for (const SweepMerging::Group& group : groups) {
      for (int m = 0; m < group.count; ++m) {
        group_of_cell[group.first + static_cast<std::size_t>(m) * stride] = -1;
      }
    }
    groups.clear();
    for (const SweepMerging::SmallCell& small : merging.small_cells[ud]) {
      const std::size_t n = small.cell;
      const double phase = c_cell_centred_indicator[n];
      const double a_low =
          c_cell_centred_indicator[n - (small.aperture_low > 0.0 ? stride : 0)] == phase
              ? small.aperture_low
              : 0.0;
      const double a_high =
          c_cell_centred_indicator[n + (small.aperture_high > 0.0 ? stride : 0)] == phase
              ? small.aperture_high
              : 0.0;
      if (!(a_low > 0.0 || a_high > 0.0)) {
        continue;
      }
      const bool up = a_high >= a_low;
      const std::size_t master = up ? n + stride : n - stride;
      std::int32_t& index = group_of_cell[master];
      if (index < 0) {
        SweepMerging::Group group;
        group.first = master;
        group.lower_face = up ? small.lower_face + stride : small.lower_face - stride;
        group.count = 1;
        group.open_volume = volume[master] * cell_volume;
        index = static_cast<std::int32_t>(groups.size());
        groups.push_back(group);
      }
      SweepMerging::Group& group = groups[static_cast<std::size_t>(index)];
      if (up) { // the small cell lies below its master: it becomes the lowest member
        group.first = n;
        group.lower_face = small.lower_face;
      }
      group.count += 1;
      group.open_volume += volume[n] * cell_volume;
      group_of_cell[n] = index;
    }
  }
}

std::vector<double> cell_centred_indicator(const std::vector<double>& c) {
  std::vector<double> indicator;
  cell_centred_indicator(c, indicator);
  return indicator;
}

void cell_centred_indicator(const std::vector<double>& c, std::vector<double>& indicator) {
  indicator.resize(c.size());
  const auto count = static_cast<std::ptrdiff_t>(c.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t m = 0; m < count; ++m) {
    const auto n = static_cast<std::size_t>(m);
    indicator[n] = c[n] > 0.5 ? 1.0 : 0.0;
  }
}

double max_sweep_courant_number(const mesher::CutCellGrid& grid,
                                const std::array<std::vector<double>, 3>& face_velocity, double dt,
                                const SweepMerging* merging) {
  double worst = 0.0;
  for (int d = 0; d < 3; ++d) {
    const std::vector<double>& u = face_velocity[static_cast<std::size_t>(d)];
    if (u.size() != grid.face_count(d)) {
      throw std::invalid_argument(
          "max_sweep_courant_number: face velocity must have grid.face_count(d) entries");
    }
    worst = std::max(worst,
                     sweep_courant_number(grid, d, u, grid.spacing * grid.spacing * dt, merging));
  }
  return worst;
}

namespace {

/// The argument checks of a sweep (sizes, direction, dt, the merging's grid).
void check_sweep_arguments(const mesher::CutCellGrid& grid, int direction,
                           const std::vector<double>& face_velocity_d, double dt,
                           const std::vector<double>& c_cell_centred_indicator,
                           const std::vector<double>& c, const SweepMerging* merging) {
  check_sizes(grid, direction, face_velocity_d, c, "advect_sweep");
  if (c_cell_centred_indicator.size() != c.size()) {
    throw std::invalid_argument(
        "advect_sweep: the cell-centred indicator must have one value per grid cell");
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("advect_sweep: dt must be positive and finite");
  }
  if (merging != nullptr && !merging->group_of_cell[static_cast<std::size_t>(direction)].empty() &&
      merging->group_of_cell[static_cast<std::size_t>(direction)].size() != grid.cell_count()) {
    throw std::invalid_argument("advect_sweep: the merging was made for another grid");
  }
}

} // namespace

void advect_sweep(const mesher::CutCellGrid& grid, int direction,
                  const std::vector<double>& face_velocity_d, double dt,
                  const std::vector<double>& c_cell_centred_indicator, std::vector<double>& c,
                  std::vector<double>& liquid_volume_flux_d, const SweepMerging* merging) {
  check_sweep_arguments(grid, direction, face_velocity_d, dt, c_cell_centred_indicator, c, merging);
  const double courant = sweep_courant_number(grid, direction, face_velocity_d,
                                              grid.spacing * grid.spacing * dt, merging);
  if (courant > courant_limit * (1.0 + 1e-12)) {
    std::ostringstream message;
    message << "advect_sweep: the per-sweep Courant number along direction " << direction << " is "
            << courant << " (max(volume in, volume out) / open volume); at most 0.5 is "
            << "allowed, reduce dt";
    throw std::invalid_argument(message.str());
  }
  detail::advect_sweep_within_courant_limit(grid, direction, face_velocity_d, dt,
                                            c_cell_centred_indicator, c, liquid_volume_flux_d,
                                            merging);
}

namespace detail {

void advect_sweep_within_courant_limit(const mesher::CutCellGrid& grid, int direction,
                                       const std::vector<double>& face_velocity_d, double dt,
                                       const std::vector<double>& c_cell_centred_indicator,
                                       std::vector<double>& c,
                                       std::vector<double>& liquid_volume_flux_d,
                                       const SweepMerging* merging) {
  check_sweep_arguments(grid, direction, face_velocity_d, dt, c_cell_centred_indicator, c, merging);
  const int d = direction;
  SweepContext s{
      grid, d,       face_velocity_d, dt, c, face_volume_flux(grid, d, face_velocity_d, dt),
      {},   nullptr, nullptr,         {}};
  if (merging != nullptr && !merging->group_of_cell[static_cast<std::size_t>(d)].empty()) {
    s.groups = &merging->groups[static_cast<std::size_t>(d)];
    s.group_of_cell = &merging->group_of_cell[static_cast<std::size_t>(d)];
  }

  // One parallel region, three work-shared loops (planes, face fluxes, cell update): few barriers,
  // which matters on a machine shared by other jobs.
  s.planes.reset(new RawPlane[grid.cell_count()]);
  liquid_volume_flux_d.resize(grid.face_count(d)); // every entry is written below
  const Eigen::Vector3i faces = grid.face_extent(d);
  const int fx = faces.x(), fy = faces.y(), fz = faces.z();
  const int cx = grid.cells.x(), cy = grid.cells.y(), cz = grid.cells.z();
  const double cell_volume = grid.cell_volume();
  const std::size_t stride = cell_stride(grid, d);
  const auto group_count =
      s.groups != nullptr ? static_cast<std::ptrdiff_t>(s.groups->size()) : std::ptrdiff_t{0};
  s.group_c.resize(static_cast<std::size_t>(group_count));
  // Mean c of a group, sum c_i V_i / V_G, in member order.
  auto group_mean = [&](const SweepMerging::Group& group) {
    double liquid = 0.0;
    for (int m = 0; m < group.count; ++m) {
      const std::size_t n = group.first + static_cast<std::size_t>(m) * stride;
      liquid += c[n] * grid.open_volume_fraction[n] * cell_volume;
    }
    return liquid / group.open_volume;
  };
#pragma omp parallel if (grid.cell_count() >= sweep_parallel_threshold)
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t g = 0; g < group_count; ++g) {
      s.group_c[static_cast<std::size_t>(g)] = group_mean((*s.groups)[static_cast<std::size_t>(g)]);
    }
    // Dynamic: the interfacial cells, whose reconstruction is the cost, lie in a few slabs.
    // Each cell's plane depends on c only, so the result does not depend on the schedule.
#pragma omp for collapse(2) schedule(dynamic, 8)
    for (int k = 0; k < cz; ++k) {
      for (int j = 0; j < cy; ++j) {
        for (int i = 0; i < cx; ++i) {
          const std::size_t n = grid.cell_index(i, j, k);
          if (grid.open_volume_fraction[n] > 0.0 && interfacial(c[n])) {
            const InterfacePlane plane = reconstruct_plane(gather_stencil(grid, c, i, j, k));
            s.planes[n] = {{plane.normal.x(), plane.normal.y(), plane.normal.z()}, plane.alpha};
          }
        }
      }
    }
#pragma omp for collapse(2) schedule(static)
    for (int k = 0; k < fz; ++k) {
      for (int j = 0; j < fy; ++j) {
        for (int i = 0; i < fx; ++i) {
          liquid_volume_flux_d[grid.face_index(d, i, j, k)] =
              face_liquid_flux(s, Eigen::Vector3i(i, j, k));
        }
      }
    }
#pragma omp for collapse(2) schedule(static)
    for (int k = 0; k < cz; ++k) {
      for (int j = 0; j < cy; ++j) {
        for (int i = 0; i < cx; ++i) {
          const std::size_t n = grid.cell_index(i, j, k);
          const double open_volume = grid.open_volume_fraction[n] * cell_volume;
          if (!(open_volume > 0.0)) {
            continue;
          }
          Eigen::Vector3i upper(i, j, k);
          upper[d] += 1;
          const std::size_t f_low = grid.face_index(d, i, j, k);
          const std::size_t f_high = grid.face_index(d, upper.x(), upper.y(), upper.z());
          const double liquid_net = liquid_volume_flux_d[f_low] - liquid_volume_flux_d[f_high];
          const double dilation = s.volume_flux[f_high] - s.volume_flux[f_low];
          c[n] += (liquid_net + c_cell_centred_indicator[n] * dilation) / open_volume;
        }
      }
    }
    // Groups: inner-face fluxes corrected so that every member ends with c_G (the flux through
    // the face above member m carries the members' excess over c_G up to m).
#pragma omp for schedule(static)
    for (std::ptrdiff_t g = 0; g < group_count; ++g) {
      const SweepMerging::Group& group = (*s.groups)[static_cast<std::size_t>(g)];
      const double c_group = group_mean(group);
      double excess = 0.0;
      for (int m = 0; m < group.count; ++m) {
        const std::size_t n = group.first + static_cast<std::size_t>(m) * stride;
        if (m + 1 < group.count) {
          excess += (c[n] - c_group) * grid.open_volume_fraction[n] * cell_volume;
          liquid_volume_flux_d[group.lower_face + static_cast<std::size_t>(m + 1) * stride] +=
              excess;
        }
        c[n] = c_group;
      }
    }
  }
}

} // namespace detail

std::array<int, 3> sweep_order(int step_index) {
  if (step_index < 0) {
    throw std::invalid_argument("sweep_order: step_index must be non-negative");
  }
  // Each pair of steps is symmetric (x y z then z y x: Strang-like, second-order splitting over the
  // pair). Rotating the middle direction between pairs was measured to be less accurate (LeVeque
  // 64^3 L1 error 2.65e-3 against 2.58e-3; docs/vof_advection.md).
  if (step_index % 2 == 0) {
    return {0, 1, 2};
  }
  return {2, 1, 0};
}

void advect_volume_fraction(const mesher::CutCellGrid& grid,
                            const std::array<std::vector<double>, 3>& face_velocity, double dt,
                            int step_index, std::vector<double>& c, VofFluxes* fluxes_out,
                            SweepMerging* merging) {
  std::vector<double> indicator = cell_centred_indicator(c);
  if (merging != nullptr) {
    update_sweep_merging(grid, indicator, *merging);
  }
  std::vector<double> scratch;
  for (const int d : sweep_order(step_index)) {
    std::vector<double>& flux =
        fluxes_out ? fluxes_out->liquid_volume[static_cast<std::size_t>(d)] : scratch;
    advect_sweep(grid, d, face_velocity[static_cast<std::size_t>(d)], dt, indicator, c, flux,
                 merging);
  }
}

double liquid_volume(const mesher::CutCellGrid& grid, const std::vector<double>& c) {
  if (c.size() != grid.cell_count()) {
    throw std::invalid_argument("liquid_volume: c must have one value per grid cell");
  }
  // Summed in fixed blocks: the same bits with any thread count.
  const double sum = detail::blocked_sum(
      c.size(), [&](std::size_t n) { return c[n] * grid.open_volume_fraction[n]; });
  return sum * grid.cell_volume();
}

} // namespace sloshkit::vof
