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

WallCells find_wall_cells(const mesher::CutCellGrid& grid) {
  const double h = grid.spacing;
  const double cell_volume = grid.cell_volume();
  const Eigen::Vector3i& cells = grid.cells;
  // Index distance from a cell's lower to its upper face normal to d.
  const std::size_t face_step[3] = {1, static_cast<std::size_t>(cells.x()),
                                    static_cast<std::size_t>(cells.x()) *
                                        static_cast<std::size_t>(cells.y())};
  WallCells walls;
  walls.slab_begin.push_back(0);
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        const double open_volume = grid.open_volume_fraction[c];
        if (!(open_volume > 0.0)) {
          continue;
        }
        // Area vector of the cell's wall (closure of its open faces) and, per axis, the part of
        // the open volume that the wall carries: V - (h^3/2)(a_- + a_+).
        WallCell wall;
        wall.cell = c;
        for (int d = 0; d < 3; ++d) {
          const auto ud = static_cast<std::size_t>(d);
          const std::size_t lower_face = grid.face_index(d, i, j, k);
          const double lower = grid.open_area_fraction[ud][lower_face];
          const double upper = grid.open_area_fraction[ud][lower_face + face_step[ud]];
          wall.area_vector[d] = -h * h * (upper - lower);
          wall.carried_volume[d] = open_volume * cell_volume - 0.5 * h * h * h * (lower + upper);
        }
        if (wall.area_vector.isZero(0.0) && wall.carried_volume.isZero(0.0)) {
          continue; // interior cell (most of them): nothing on a wall
        }
        wall.centre = grid.cell_centre(i, j, k);
        walls.cells.push_back(wall);
      }
    }
    walls.slab_begin.push_back(walls.cells.size());
  }
  return walls;
}

CutFaces find_cut_faces(const mesher::CutCellGrid& grid, const MacGeometry& mac) {
  CutFaces faces;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    for_each_open_face(
        grid, mac, e,
        [&](const OpenFace& face) {
          if (grid.open_area_fraction[ue][face.index] < 1.0 ||
              grid.open_volume_fraction[face.left] < 1.0 ||
              grid.open_volume_fraction[face.right] < 1.0) {
            faces[ue].push_back(face);
          }
        },
        false);
  }
  return faces;
}

Eigen::Vector3d cut_face_pressure_excess(const mesher::CutCellGrid& grid, const CutFaces& faces,
                                         const FaceArray& face_mass, const FaceArray& beta,
                                         const std::vector<double>& pressure) {
  const double h = grid.spacing;
  Eigen::Vector3d excess = Eigen::Vector3d::Zero();
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    for (const OpenFace& face : faces[ue]) {
      const double weight = face_mass[ue][face.index] * beta[ue][face.index] / h -
                            grid.open_area_fraction[ue][face.index] * h * h;
      excess[e] += weight * (pressure[face.right] - pressure[face.left]);
    }
  }
  return excess;
}

WallLoads compute_wall_loads(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                             const WallCells& walls, const std::vector<double>& pressure,
                             const std::vector<double>& cell_mass, const FrameMotion& frame,
                             const FaceArray& viscous_force, const WallExchange& wall_exchange,
                             double dt) {
  const double h = grid.spacing;
  const double cell_volume = grid.cell_volume();
  const auto slabs = static_cast<int>(walls.slab_begin.size()) - 1;
  std::vector<Partial> slab(static_cast<std::size_t>(slabs + 1));

#pragma omp parallel for schedule(static)
  for (int k = 0; k < slabs; ++k) {
    Partial& part = slab[static_cast<std::size_t>(k)];
    for (std::size_t m = walls.slab_begin[static_cast<std::size_t>(k)];
         m < walls.slab_begin[static_cast<std::size_t>(k) + 1]; ++m) {
      const WallCell& wall = walls.cells[m];
      const std::size_t c = wall.cell;
      const Eigen::Vector3d& xc = wall.centre;
      const double density = cell_mass[c] / (grid.open_volume_fraction[c] * cell_volume);
      const Eigen::Vector3d gradient = density * position_acceleration(frame, xc);
      const Eigen::Vector3d f =
          pressure[c] * wall.area_vector + gradient.cwiseProduct(wall.carried_volume);
      part.pressure_force += f;
      if (grid.wall_area[c] > 0.0) {
        part.pressure_moment += grid.wall_centroid[c].cross(f);
      } else {
        // Walls on grid faces (box grids): component d acts on the face it closes.
        for (int d = 0; d < 3; ++d) {
          part.pressure_moment +=
              wall_moment_arm(grid, wall, d).cross(f[d] * Eigen::Vector3d::Unit(d));
        }
      }
    }
  }

  // Viscous part: the force on the wall from face f is -F_f e_e at the face centre x_f, so per
  // axis e only sum F_f and sum F_f x_f are needed (moment = -(sum F_f x_f) x e_e). x_f is affine
  // in the face's indices, x_f = origin + h (i, j, k) + (h/2)(1, 1, 1) - (h/2) e_e, so the sums
  // run over F_f and F_f (i, j, k) and x_f enters once per axis.
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const Eigen::Vector3i n = grid.face_extent(e);
    struct FaceSums {
      double force = 0.0;
      Eigen::Vector3d index_moment = Eigen::Vector3d::Zero(); ///< sum F_f (i, j, k)
    };
    std::vector<FaceSums> face_slab(static_cast<std::size_t>(n.z()));
    const std::vector<double>& force = viscous_force[ue];
    for_each_open_face(grid, mac, e, [&](const OpenFace& face) {
      FaceSums& part = face_slab[static_cast<std::size_t>(face.k)];
      const double f = force[face.index];
      part.force += f;
      part.index_moment += f * Eigen::Vector3d(face.i, face.j, face.k);
    });
    FaceSums sums; // slabs in order: the same bits with any thread count
    for (const FaceSums& part : face_slab) {
      sums.force += part.force;
      sums.index_moment += part.index_moment;
    }
    const Eigen::Vector3d offset =
        grid.origin + 0.5 * h * (Eigen::Vector3d::Ones() - Eigen::Vector3d::Unit(e));
    const Eigen::Vector3d first_moment = sums.force * offset + h * sums.index_moment;
    const Eigen::Vector3d unit = Eigen::Vector3d::Unit(e);
    slab.back().viscous_force -= sums.force * unit;
    slab.back().viscous_moment -= first_moment.cross(unit);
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

void add_contact_line_load(const ForceAndMoment& capillary_on_fluid, WallLoads& loads) {
  loads.contact_line_force = -capillary_on_fluid.force;
  loads.contact_line_moment = -capillary_on_fluid.moment;
  loads.force += loads.contact_line_force;
  loads.moment_about_origin += loads.contact_line_moment;
}

} // namespace sloshkit::vof::detail
