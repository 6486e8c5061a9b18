// Wall force and moment of one step; the definitions are in wall_loads.hpp.

#include "wall_loads.hpp"

#include "body_acceleration.hpp"

namespace sloshkit::vof::detail {
namespace {

struct Partial {
  Eigen::Vector3d pressure_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d pressure_moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d viscous_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d viscous_moment = Eigen::Vector3d::Zero();
};

} // namespace

WallLoads compute_wall_loads(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                             const std::vector<double>& pressure,
                             const std::vector<double>& cell_mass, const FrameMotion& frame,
                             const FaceArray& viscous_force, const WallExchange& wall_exchange,
                             double dt) {
  const double h = grid.spacing;
  const double cell_volume = grid.cell_volume();
  const Eigen::Vector3i& cells = grid.cells;
  std::vector<Partial> slab(static_cast<std::size_t>(cells.z() + 1));
  // Index distance from a cell's lower to its upper face normal to d.
  const std::size_t face_step[3] = {1, static_cast<std::size_t>(cells.x()),
                                    static_cast<std::size_t>(cells.x()) *
                                        static_cast<std::size_t>(cells.y())};

#pragma omp parallel for schedule(static)
  for (int k = 0; k < cells.z(); ++k) {
    Partial& part = slab[static_cast<std::size_t>(k)];
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        const double open_volume = grid.open_volume_fraction[c];
        if (!(open_volume > 0.0)) {
          continue;
        }
        // Area vector of the cell's wall (closure of its open faces) and, per axis, the part of
        // the open volume that the wall carries: V - (h^3/2)(a_- + a_+).
        Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
        Eigen::Vector3d carried_volume = Eigen::Vector3d::Zero();
        for (int d = 0; d < 3; ++d) {
          const auto ud = static_cast<std::size_t>(d);
          const std::size_t lower_face = grid.face_index(d, i, j, k);
          const double lower = grid.open_area_fraction[ud][lower_face];
          const double upper = grid.open_area_fraction[ud][lower_face + face_step[ud]];
          area_vector[d] = -h * h * (upper - lower);
          carried_volume[d] = open_volume * cell_volume - 0.5 * h * h * h * (lower + upper);
        }
        if (area_vector.isZero(0.0) && carried_volume.isZero(0.0)) {
          continue; // interior cell (most of them): nothing on a wall
        }
        const Eigen::Vector3d xc = grid.cell_centre(i, j, k);
        const double density = cell_mass[c] / (open_volume * cell_volume);
        const Eigen::Vector3d gradient = density * position_acceleration(frame, xc);
        const Eigen::Vector3d f = pressure[c] * area_vector + gradient.cwiseProduct(carried_volume);
        part.pressure_force += f;
        if (grid.wall_area[c] > 0.0) {
          part.pressure_moment += grid.wall_centroid[c].cross(f);
        } else {
          // Walls on grid faces (box grids): component d acts on the face it closes.
          for (int d = 0; d < 3; ++d) {
            Eigen::Vector3d arm = xc;
            arm[d] += area_vector[d] > 0.0 ? 0.5 * h : (area_vector[d] < 0.0 ? -0.5 * h : 0.0);
            part.pressure_moment += arm.cross(f[d] * Eigen::Vector3d::Unit(d));
          }
        }
      }
    }
  }

  // Viscous part: the force on the wall from face f is -F_f e_e at the face centre x_f, so per
  // axis e only sum F_f and sum F_f x_f are needed (moment = -(sum F_f x_f) x e_e).
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const Eigen::Vector3i n = grid.face_extent(e);
    struct FaceSums {
      double force = 0.0;
      Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
    };
    std::vector<FaceSums> face_slab(static_cast<std::size_t>(n.z()));
    const std::vector<double>& force = viscous_force[ue];
    for_each_open_face(grid, mac, e, [&](const OpenFace& face) {
      FaceSums& part = face_slab[static_cast<std::size_t>(face.k)];
      const double f = force[face.index];
      part.force += f;
      part.first_moment += f * face_centre(grid, e, face.i, face.j, face.k);
    });
    const Eigen::Vector3d unit = Eigen::Vector3d::Unit(e);
    for (const FaceSums& part : face_slab) {
      slab.back().viscous_force -= part.force * unit;
      slab.back().viscous_moment -= part.first_moment.cross(unit);
    }
  }

  WallLoads loads;
  for (const Partial& part : slab) {
    loads.pressure_force += part.pressure_force;
    loads.pressure_moment += part.pressure_moment;
    loads.viscous_force += part.viscous_force;
    loads.viscous_moment += part.viscous_moment;
  }
  loads.wall_layer_force = wall_exchange.momentum / dt;
  loads.wall_layer_moment = wall_exchange.angular_momentum / dt;
  loads.force = loads.pressure_force + loads.viscous_force + loads.wall_layer_force;
  loads.moment_about_origin =
      loads.pressure_moment + loads.viscous_moment + loads.wall_layer_moment;
  return loads;
}

} // namespace sloshkit::vof::detail
