#pragma once
// The plant model files (TOML) of `slosh run`. Every key is checked; a message (InputError) names
// the file, the key and what is allowed.

#include "sloshkit/coupling/emm_plant.hpp"
#include "sloshkit/coupling/nonlinear_emm_plant.hpp"
#include "sloshkit/coupling/spring_mass_plant.hpp"

#include <Eigen/Core>

#include <filesystem>

namespace sloshkit::cli {

/// The EMM model file (docs/coupling.md, `slosh run`): model = "four_coefficient", tables [x], [y],
/// [z] with A_s, B_s, C_s, K_s (an absent axis has no slosh).
coupling::EmmModel read_emm_model(const std::filesystem::path& file);

/// The pendulum plant's spring-mass model, from either of two files with model = "spring_mass":
///  * the plant's own: mass [kg], natural_frequency [rad/s], damping_ratio [-],
///    attachment_point [m from O], normal_axis (the mass moves normal to it);
///  * the fit `slosh identify --model spring_mass` writes: one table [x], [y] or [z] (the fitted
///    axis a) with slosh_mass, natural_frequency, damping_ratio, lever_arm L. Its model
///    z'' = -w^2 z - 2 zeta w z' - m L^2 Omega', Gamma_s = -z'' is the plant's mass at
///    attachment_point = `tank_centre`, moving in the plane normal to a (normal_axis = a):
///    linearised about rest, a rotation about a moves it tangentially at the distance d of the tank
///    centre from the axis, so the file's L must equal d (0.1 % relative) or it is rejected.
coupling::SpringMassParams read_pendulum_model(const std::filesystem::path& file,
                                               const Eigen::Vector3d& tank_centre);

/// The nonlinear EMM plant's model file, as `slosh campaign` writes it (model = "nonlinear_emm":
/// slosh_mass [kg], natural_frequency, damping_ratio, rest_position [m from O] and
/// non_rotating_inertia [kg m^2] as arrays over the body axes, total_mass [kg] of the fit).
coupling::NonlinearEmmParams read_nonlinear_emm_model(const std::filesystem::path& file);

} // namespace sloshkit::cli
