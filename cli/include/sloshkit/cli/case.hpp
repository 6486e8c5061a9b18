#pragma once
// The typed case: what `load_case` makes of a case directory's case.toml. One plain struct per
// section; every field is declared once, with type, unit, default, range and help, in
// case_schema.cpp, which is what `slosh schema` prints and what the loader checks against.
// SI units throughout (angles in degrees say so in their names). The member initialisers are only
// zeros: the defaults live in the schema, and a Case comes from load_case.

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace sloshkit::cli {

enum class BodyAxis { x, y, z };

enum class TankShape { cylinder, sphere };
enum class HeadKind { torispherical, hemispherical, ellipsoidal, flat };

/// [tank]: inside dimensions of the tank and where it sits in the body frame.
struct TankSpec {
  TankShape shape = TankShape::cylinder;
  double diameter = 0.0;        ///< inside diameter of the cylinder (or the sphere), m
  double straight_length = 0.0; ///< length of the cylindrical part between the tangent lines, m
  HeadKind head = HeadKind::torispherical;
  double dish_factor = 0.0;             ///< torispherical crown (dish) radius / diameter
  double knuckle_factor = 0.0;          ///< torispherical knuckle radius / diameter
  double ellipsoidal_depth_ratio = 0.0; ///< ellipsoidal head depth / diameter (2:1 head: 0.25)
  BodyAxis axis = BodyAxis::x;          ///< body axis the tank's axis of symmetry is parallel to
  Eigen::Vector3d centre_from_cog = Eigen::Vector3d::Zero(); ///< tank centre from O, body frame, m
};

/// [fluid]: the liquid and the gas (ullage).
struct FluidSpec {
  double liquid_density = 0.0;    ///< kg/m^3
  double liquid_viscosity = 0.0;  ///< dynamic viscosity, Pa s
  double gas_density = 0.0;       ///< kg/m^3
  double gas_viscosity = 0.0;     ///< dynamic viscosity, Pa s
  double surface_tension = 0.0;   ///< N/m
  double contact_angle_deg = 0.0; ///< static contact angle measured in the liquid, degrees

  /// The static contact angle in radians, as the solver and the mesher take it.
  double contact_angle_radians() const {
    return contact_angle_deg * 3.14159265358979323846 / 180.0;
  }
};

/// [environment]: the acceleration field the tank sits in.
struct EnvironmentSpec {
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero(); ///< body frame, m/s^2 (0 in orbit)
};

/// [grid]: the Cartesian cut-cell grid.
struct GridSpec {
  double cell_size = 0.0;           ///< edge of the cubic cells, m
  double tiny_cell_threshold = 0.0; ///< cut cells with a smaller open-volume fraction are closed
};

enum class InitialState { settled, both_ends, menisci, region };
enum class RegionShape { box, sphere };
enum class Phase { liquid, gas };

/// [initial]: where the liquid is at t = 0.
struct InitialSpec {
  std::optional<double> fill_ratio; ///< liquid volume / tank volume (absent for state = region)
  InitialState state = InitialState::settled;
  Eigen::Vector3d settle_direction = Eigen::Vector3d::Zero(); ///< liquid collects towards this
  RegionShape region_shape = RegionShape::box;
  Eigen::Vector3d region_centre = Eigen::Vector3d::Zero(); ///< from the tank centre, body axes, m
  std::optional<Eigen::Vector3d> region_half_extents;      ///< box half side lengths, m
  std::optional<double> region_radius;                     ///< sphere radius, m
  Phase region_phase = Phase::liquid; ///< the phase inside the region; the rest is the other one
};

enum class WheelModel { filtered, ideal };

/// [spacecraft]: the dry structure with its reaction wheels.
struct SpacecraftSpec {
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); ///< about O, body frame, kg m^2
  bool inertia_includes_liquid = false; ///< true: `inertia` is I_sat = I_dry + J_l0 (frozen liquid)
  double mass = 0.0;                    ///< dry mass, kg
  std::optional<Eigen::Vector3d> dry_com_offset; ///< dry CoM from O, m; absent: from O = total CoM
  Eigen::Vector3d initial_rate = Eigen::Vector3d::Zero();     ///< body rate at t = 0, rad/s
  Eigen::Vector3d initial_attitude = Eigen::Vector3d::Zero(); ///< rotation vector, rad
  double wheel_torque_limit = 0.0;                            ///< |torque| per wheel, N m
  double wheel_momentum_limit = 0.0;                          ///< |momentum| per wheel, N m s
  WheelModel wheel_model = WheelModel::filtered;
  Eigen::Vector3d disturbance_torque = Eigen::Vector3d::Zero(); ///< constant, body frame, N m
};

enum class ExcitationKind { none, bang_stop_bang, table, closed_loop, prescribed_rate };
enum class AxisSet { x, y, z, xy, xz, yz, xyz };

/// [excitation]: what drives the spacecraft.
struct ExcitationSpec {
  ExcitationKind kind = ExcitationKind::none;
  AxisSet axes = AxisSet::x;
  double torque = 0.0;              ///< bang torque commanded on each excited axis, N m
  double start = 0.0;               ///< start of the first bang, s
  std::optional<double> t_dur;      ///< length of each bang, s
  std::optional<double> t_dwell;    ///< coast between the bangs, s
  std::filesystem::path table_file; ///< absolute; empty when not given
};

enum class ControllerKind { open_loop, pd, pid, pid_slosh_comp };
enum class ControllerTuning { gains, pole_placement };

/// [controller]: attitude control (used by excitation.kind = closed_loop).
struct ControllerSpec {
  ControllerKind kind = ControllerKind::open_loop;
  ControllerTuning tuning = ControllerTuning::pole_placement;
  Eigen::Vector3d kp = Eigen::Vector3d::Zero();              ///< N m/rad per axis
  Eigen::Vector3d ki = Eigen::Vector3d::Zero();              ///< N m/(rad s) per axis
  Eigen::Vector3d kd = Eigen::Vector3d::Zero();              ///< N m s/rad per axis
  double natural_frequency = 0.0;                            ///< closed-loop pole pair, rad/s
  double damping_ratio = 0.0;                                ///< of the pole pair
  double integral_pole_ratio = 0.0;                          ///< integral pole / natural_frequency
  Eigen::Vector3d target_attitude = Eigen::Vector3d::Zero(); ///< rotation vector, rad
  std::filesystem::path emm_model_file;                      ///< absolute; empty when not given
  bool governor = false;
  double governor_max_torque = 0.0;       ///< N m
  double governor_max_pad_pressure = 0.0; ///< Pa
};

enum class PlantKind { cfd, emm, pendulum, nonlinear_emm, narx };

/// [plant]: what produces the slosh loads.
struct PlantSpec {
  PlantKind kind = PlantKind::cfd;
  std::filesystem::path model_file; ///< absolute; empty when not given
};

/// [sensors]: the measurement suites (MSS gyro and accelerometer, LSS pads).
struct SensorsSpec {
  double gyro_rate = 0.0;                                           ///< Hz
  double gyro_angle_random_walk = 0.0;                              ///< sigma_v, rad/s^0.5
  double gyro_rate_random_walk = 0.0;                               ///< sigma_u, rad/s^1.5
  double accelerometer_rate = 0.0;                                  ///< Hz
  double accelerometer_noise = 0.0;                                 ///< 1-sigma per sample, m/s^2
  Eigen::Vector3d accelerometer_position = Eigen::Vector3d::Zero(); ///< from O, m
  double pad_rate = 0.0;                                            ///< Hz
  double pad_noise = 0.0;                                           ///< 1-sigma per sample, Pa
  double pad_threshold = 0.0;                                       ///< activation pressure, Pa
  double pad_full_scale = 0.0; ///< pressure at the top code, Pa
  int pad_resolution_bits = 0;
  int noise_seed = 0;
};

/// [pads]: placement of the LSS pressure pads on the tank wall (vof_solver/pad_pressures.hpp).
struct PadsSpec {
  bool enabled = true; ///< sample the pads (CFD plant only)
  int pads_per_strip = 0;
  double size = 0.0;   ///< edge of a square pad, m
  int wall_strips = 0; ///< strips along the straight part, equally spaced in azimuth
  double wall_first_angle_deg = 0.0;
  double wall_axial_start = 0.0; ///< m, centre of pad 0 from the tank centre along +axis
  double wall_pitch = 0.0;       ///< m between pad centres
  bool cap_strips = true;        ///< one strip across each head, through its apex
  double cap_angle_deg = 0.0;
  double cap_pitch = 0.0; ///< m of arc length between pad centres
};

/// [run]: time stepping.
struct RunSpec {
  double duration = 0.0; ///< s
  double dt_max = 0.0;   ///< s
  double cfl = 0.0;
  int threads = 0;                  ///< OpenMP threads; 0: the OpenMP default
  double checkpoint_interval = 0.0; ///< s; 0: no checkpoints
  int coupling_iterations = 0;      ///< rigid-body/plant passes per step after the first
};

/// [output]: what is written where.
struct OutputSpec {
  std::filesystem::path directory; ///< absolute (output.directory resolved against the case)
  double history_interval = 0.0;   ///< s; 0: every step
  double vtk_interval = 0.0;       ///< s; 0: no VTK fields
};

/// [case]: free text about the case.
struct CaseInfo {
  std::string description;
};

/// Where a key was written in case.toml (1-based).
struct SourcePosition {
  int line = 0;
  int column = 0;
};

/// Where each key given in case.toml was written; keys left at their default are absent.
using KeyPositions = std::map<std::string, SourcePosition>;

struct Case {
  std::filesystem::path directory; ///< the case directory, as given
  std::filesystem::path file;      ///< directory / "case.toml"
  CaseInfo info;
  TankSpec tank;
  FluidSpec fluid;
  EnvironmentSpec environment;
  GridSpec grid;
  InitialSpec initial;
  SpacecraftSpec spacecraft;
  ExcitationSpec excitation;
  ControllerSpec controller;
  PlantSpec plant;
  SensorsSpec sensors;
  PadsSpec pads;
  RunSpec run;
  OutputSpec output;
  KeyPositions positions; ///< of the keys' values
};

/// "cases/x/case.toml:12:5" where `key` was written, or the file alone for a key left at its
/// default: the start of a message about that key.
std::string key_location(const Case& the_case, const std::string& key);

/// Coupling steps between history rows: output.history_interval / run.dt_max rounded, at least 1
/// (history_interval 0: every step). Throws InputError at output.history_interval with
/// history_interval_problem's message when there is one.
int history_interval_steps(const Case& the_case);
/// Why the quotient above is refused ("" when it is not): it must be a count an int holds (the
/// simulation counts the steps between rows in an int).
std::string history_interval_problem(const Case& the_case);

/// 1 for each body axis in the set, 0 for the others: AxisSet::xz -> (1, 0, 1).
Eigen::Vector3d axis_mask(AxisSet axes);

/// Reads `<directory>/case.toml`, checks every key against the schema (types, ranges, unknown
/// keys, the cross-parameter rules) and fills in the defaults.
/// Throws InputError (input_error.hpp) naming the file, the key, the value and what is allowed.
Case load_case(const std::filesystem::path& directory);

} // namespace sloshkit::cli
