// The fluid's momenta: relative to B on the faces, the rigid rotation from the cells; the
// definition is in fluid_mass.hpp.

#include "fluid_momenta.hpp"

namespace sloshkit::vof::detail {

namespace {

/// sum += p and moment += r x p for p = value e_e, component by component. The same bits as the
/// vector sums: the terms left out are zeros, and adding a zero leaves a sum that starts at +0
/// unchanged (in round-to-nearest a sum of such terms is never -0).
void add_axial(int e, double value, const Eigen::Vector3d& r, Eigen::Vector3d& sum,
               Eigen::Vector3d& moment) {
  const int t1 = (e + 1) % 3, t2 = (e + 2) % 3;
  sum[e] += value;
  // (r x e_e)_t1 = r_t2, (r x e_e)_t2 = -r_t1.
  moment[t1] += r[t2] * value;
  moment[t2] -= r[t1] * value;
}

} // namespace

FluidMomenta fluid_momenta(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                           const std::vector<double>& cell_mass, const FaceArray& velocity,
                           const Eigen::Vector3d& w) {
  FluidMomenta momenta;
  for (int e = 0; e < 3; ++e) {
    const std::vector<double>& u = velocity[static_cast<std::size_t>(e)];
    // Per k slab in parallel, the slabs then added in order: the same bits with any thread count.
    std::vector<FluidMomenta> slab(static_cast<std::size_t>(grid.face_extent(e).z()));
    for_each_open_face(grid, mac, e, [&](const OpenFace& face) {
      const double face_mass = 0.5 * (cell_mass[face.left] + cell_mass[face.right]);
      const Eigen::Vector3d r = face_centre(grid, e, face.i, face.j, face.k);
      const double uf = u[face.index];
      FluidMomenta& part = slab[static_cast<std::size_t>(face.k)];
      add_axial(e, face_mass * uf, r, part.linear, part.angular);
      part.kinetic_energy += 0.5 * face_mass * uf * uf;
    });
    for (const FluidMomenta& part : slab) {
      momenta.linear += part.linear;
      momenta.angular += part.angular;
      momenta.kinetic_energy += part.kinetic_energy;
    }
  }
  // The rigid rotation with the tank, from the point masses whose m, r_c and J_O are also the
  // frozen fluid's, so that a fluid at rest in B has the slosh loads zero on any grid.
  momenta.mass_properties = fluid_mass_properties(grid, cell_mass);
  const FluidMassProperties& rigid = momenta.mass_properties;
  momenta.linear += rigid.mass * w.cross(rigid.centre);
  momenta.angular += rigid.inertia * w;
  return momenta;
}

} // namespace sloshkit::vof::detail
