// The fluid's momenta on the faces and in the wall cells; the definition is in fluid_mass.hpp.

#include "fluid_momenta.hpp"

namespace sloshkit::vof::detail {

FluidMomenta fluid_momenta(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                           const WallCells& walls, const std::vector<double>& cell_mass,
                           const FaceArray& velocity, const Eigen::Vector3d& w) {
  FluidMomenta momenta;
  for (int e = 0; e < 3; ++e) {
    const std::vector<double>& u = velocity[static_cast<std::size_t>(e)];
    for_each_open_face(
        grid, mac, e,
        [&](const OpenFace& face) {
          const double face_mass = 0.5 * (cell_mass[face.left] + cell_mass[face.right]);
          const Eigen::Vector3d r = face_centre(grid, e, face.i, face.j, face.k);
          const double uf = u[face.index];
          const Eigen::Vector3d p = face_mass * (w.cross(r)[e] + uf) * Eigen::Vector3d::Unit(e);
          momenta.linear += p;
          momenta.angular += r.cross(p);
          momenta.kinetic_energy += 0.5 * face_mass * uf * uf;
        },
        /*in_parallel=*/false);
  }
  const double cell_volume = grid.cell_volume();
  for (const WallCell& wall : walls.cells) {
    const std::size_t c = wall.cell;
    const double open_volume = grid.open_volume_fraction[c];
    const Eigen::Vector3d rigid = w.cross(wall.centre);
    for (int e = 0; e < 3; ++e) {
      const double carried = wall.carried_volume[e];
      if (carried == 0.0) {
        continue;
      }
      const Eigen::Vector3d p = cell_mass[c] * carried / (open_volume * cell_volume) * rigid[e] *
                                Eigen::Vector3d::Unit(e);
      momenta.linear += p;
      momenta.angular += wall_moment_arm(grid, wall, e).cross(p);
    }
  }
  return momenta;
}

} // namespace sloshkit::vof::detail
