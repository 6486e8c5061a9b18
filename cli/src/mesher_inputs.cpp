// The case's [tank], [grid] and [initial] in the mesher's terms. The case loader has already
// enforced the geometric rules (case_checks.cpp), so the mesher's own checks only catch what the
// loader cannot see.
#include "sloshkit/cli/mesher_inputs.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/mesher/unresolved_geometry.hpp"

#include <cstdio>
#include <stdexcept>

namespace sloshkit::cli {
namespace {

mesher::HeadSpec head_spec(const TankSpec& tank) {
  switch (tank.head) {
  case HeadKind::torispherical:
    return mesher::torispherical_head(tank.dish_factor, tank.knuckle_factor);
  case HeadKind::hemispherical:
    return mesher::hemispherical_head();
  case HeadKind::ellipsoidal: {
    mesher::HeadSpec head = mesher::ellipsoidal_2_to_1_head();
    head.depth_factor = tank.ellipsoidal_depth_ratio;
    return head;
  }
  case HeadKind::flat:
    return mesher::flat_head();
  }
  return mesher::flat_head();
}

mesher::TankAxis tank_axis(BodyAxis axis) {
  switch (axis) {
  case BodyAxis::x:
    return mesher::TankAxis::x;
  case BodyAxis::y:
    return mesher::TankAxis::y;
  case BodyAxis::z:
    return mesher::TankAxis::z;
  }
  return mesher::TankAxis::x;
}

std::string litres(double volume) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g L", volume * 1e3);
  return buffer;
}

} // namespace

mesher::TankSpec to_tank_spec(const TankSpec& tank) {
  if (tank.shape == TankShape::sphere) {
    mesher::TankSpec spec = mesher::sphere_tank_spec(tank.diameter, tank.centre_from_cog);
    spec.axis = tank_axis(tank.axis);
    return spec;
  }
  mesher::TankSpec spec;
  spec.inside_diameter = tank.diameter;
  spec.straight_length = tank.straight_length;
  spec.lower_head = head_spec(tank);
  spec.upper_head = head_spec(tank);
  spec.axis = tank_axis(tank.axis);
  spec.centre = tank.centre_from_cog;
  return spec;
}

mesher::Tank make_tank(const Case& the_case) {
  try {
    return mesher::Tank(to_tank_spec(the_case.tank));
  } catch (const std::invalid_argument& error) {
    throw InputError(the_case.file.string() + ": [tank]: " + error.what());
  }
}

mesher::CutCellGrid build_case_grid(const Case& the_case, const mesher::Tank& tank,
                                    mesher::SmallCellReport* closed) {
  mesher::CutCellGrid grid;
  try {
    grid = mesher::build_cut_cell_grid(tank, the_case.grid.cell_size);
  } catch (const mesher::UnresolvedGeometryError& error) {
    char size[32];
    std::snprintf(size, sizeof size, "%g", the_case.grid.cell_size);
    throw InputError(the_case.file.string() + ": [tank] cannot be meshed with grid.cell_size = " +
                     size + " m: " + error.what() +
                     " (a head much shallower than a cell, or a crown so flat that its radius "
                     "loses the digits the integrals need); allowed: a deeper head "
                     "(ellipsoidal_depth_ratio, a smaller dish_factor), or head = \"flat\"");
  }
  const mesher::SmallCellReport report =
      mesher::close_small_cells(grid, the_case.grid.tiny_cell_threshold);
  if (closed != nullptr) {
    *closed = report;
  }
  return grid;
}

InitialLiquid initial_liquid(const Case& the_case, const mesher::Tank& tank) {
  const InitialSpec& initial = the_case.initial;
  InitialLiquid liquid;
  switch (initial.state) {
  case InitialState::settled: {
    const mesher::SettledFill fill =
        mesher::settled_liquid(tank, *initial.fill_ratio, initial.settle_direction);
    liquid.region = fill.region;
    liquid.volume = fill.liquid_volume;
    return liquid;
  }
  case InitialState::both_ends:
    liquid.region = mesher::both_ends_liquid(tank, *initial.fill_ratio);
    liquid.volume = mesher::liquid_volume(tank, liquid.region);
    return liquid;
  case InitialState::menisci:
    try {
      liquid.region =
          mesher::menisci_liquid(tank, *initial.fill_ratio, the_case.fluid.contact_angle_radians());
    } catch (const std::invalid_argument& e) {
      throw InputError(the_case.file.string() + ": initial.state = \"menisci\": " + e.what());
    }
    liquid.volume = mesher::liquid_volume(tank, liquid.region);
    return liquid;
  case InitialState::region:
    break;
  }
  const Eigen::Vector3d centre = tank.spec().centre + initial.region_centre;
  if (initial.region_shape == RegionShape::box) {
    liquid.region = mesher::box_liquid(centre - *initial.region_half_extents,
                                       centre + *initial.region_half_extents);
  } else {
    liquid.region = mesher::sphere_liquid(centre, *initial.region_radius);
  }
  liquid.liquid_outside_region = initial.region_phase == Phase::gas;
  const double inside = mesher::liquid_volume(tank, liquid.region);
  liquid.volume = liquid.liquid_outside_region ? tank.volume() - inside : inside;
  if (!(inside > 0.0) || !(inside < tank.volume())) {
    throw InputError(the_case.file.string() + ": initial.state = \"region\": the region holds " +
                     litres(inside) + " of the tank's " + litres(tank.volume()) +
                     "; allowed: a region holding part of the tank (move it with "
                     "initial.region_centre or resize it)");
  }
  return liquid;
}

std::vector<double> initial_liquid_fraction(const InitialLiquid& liquid, const mesher::Tank& tank,
                                            const mesher::CutCellGrid& grid) {
  std::vector<double> fraction = mesher::initial_liquid_fraction(tank, grid, liquid.region);
  if (liquid.liquid_outside_region) {
    for (std::size_t cell = 0; cell < fraction.size(); ++cell) {
      fraction[cell] = grid.open_volume_fraction[cell] > 0.0 ? 1.0 - fraction[cell] : 0.0;
    }
  }
  return fraction;
}

} // namespace sloshkit::cli
