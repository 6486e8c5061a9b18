// The case-file schema: every parameter of case.toml, declared once. Each declaration binds a
// dotted TOML name to its field in the Case struct and gives its type, SI unit, default (or that
// it is required), allowed range and help text. Rules that involve several parameters (knuckle
// radius below the dish radius, grid fine enough for the tank, files required by a kind...) are in
// case_checks.cpp. Reference values: the SPICEsat paper (Fogel, Mishra & Burlion, AIAA 2023-1878)
// as summarised in docs/equations.md.
#include "sloshkit/cli/case_schema.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace sloshkit::cli {
namespace {

template <class T> struct is_optional : std::false_type {};
template <class T> struct is_optional<std::optional<T>> : std::true_type {};

/// How a parameter may be absent.
struct Given {
  Presence presence;
  Value default_value;
  std::string note;
};
Given required() {
  return {Presence::required, Value{}, ""};
}
Given defaults(Value value) {
  return {Presence::defaulted, std::move(value), ""};
}
// Without this a string literal would become the variant's bool.
template <std::size_t N> Given defaults(const char (&value)[N]) {
  return defaults(Value(std::string(value)));
}
Given when(std::string note) {
  return {Presence::conditional, Value{}, std::move(note)};
}

Range any() {
  return {};
}
Range positive() {
  return {0.0, false, std::nullopt, true};
}
Range non_negative() {
  return {0.0, true, std::nullopt, true};
}
Range closed(double lo, double hi) {
  return {lo, true, hi, true};
}
Range open(double lo, double hi) {
  return {lo, false, hi, false};
}

Parameter make(std::string name, ParameterType type, std::string unit, Range range, Given given,
               std::string help) {
  Parameter p;
  p.name = std::move(name);
  p.type = type;
  p.unit = std::move(unit);
  p.range = range;
  p.presence = given.presence;
  p.default_value = std::move(given.default_value);
  p.condition = std::move(given.note);
  p.help = std::move(help);
  return p;
}

/// Stores and fetches a field given as a generic accessor `[](auto& c) -> auto& {...}`, for a
/// plain field of type T or a std::optional<T>.
template <class T, class Field> void bind(Parameter& p, Field field) {
  p.store = [field](Case& c, const Value& v) { field(c) = std::get<T>(v); };
  p.fetch = [field](const Case& c) -> std::optional<Value> {
    const auto& stored = field(c);
    if constexpr (is_optional<std::decay_t<decltype(stored)>>::value) {
      if (!stored) {
        return std::nullopt;
      }
      return Value(*stored);
    } else {
      return Value(stored);
    }
  };
}

template <class Field>
Parameter real(std::string name, Field field, std::string unit, Range range, Given given,
               std::string help) {
  Parameter p = make(std::move(name), ParameterType::real, std::move(unit), range, std::move(given),
                     std::move(help));
  bind<double>(p, field);
  return p;
}

template <class Field>
Parameter vector3(std::string name, Field field, std::string unit, Range range, Given given,
                  std::string help) {
  Parameter p = make(std::move(name), ParameterType::vector3, std::move(unit), range,
                     std::move(given), std::move(help));
  bind<Eigen::Vector3d>(p, field);
  return p;
}

template <class Field>
Parameter matrix3(std::string name, Field field, std::string unit, Given given, std::string help) {
  Parameter p = make(std::move(name), ParameterType::matrix3, std::move(unit), any(),
                     std::move(given), std::move(help));
  bind<Eigen::Matrix3d>(p, field);
  return p;
}

template <class Field>
Parameter boolean(std::string name, Field field, Given given, std::string help) {
  Parameter p =
      make(std::move(name), ParameterType::boolean, "", any(), std::move(given), std::move(help));
  bind<bool>(p, field);
  return p;
}

template <class Field>
Parameter text(std::string name, Field field, Given given, std::string help) {
  Parameter p =
      make(std::move(name), ParameterType::text, "", any(), std::move(given), std::move(help));
  bind<std::string>(p, field);
  return p;
}

template <class Field>
Parameter integer(std::string name, Field field, std::string unit, Range range, Given given,
                  std::string help) {
  Parameter p = make(std::move(name), ParameterType::integer, std::move(unit), range,
                     std::move(given), std::move(help));
  // The range keeps every accepted value inside int.
  p.store = [field](Case& c, const Value& v) {
    field(c) = static_cast<int>(std::get<std::int64_t>(v));
  };
  p.fetch = [field](const Case& c) -> std::optional<Value> {
    return Value(static_cast<std::int64_t>(field(c)));
  };
  return p;
}

/// A path relative to the case directory (or absolute), stored absolute; "" means not given.
template <class Field>
Parameter path(std::string name, ParameterType type, Field field, Given given, std::string help) {
  Parameter p = make(std::move(name), type, "", any(), std::move(given), std::move(help));
  p.store = [field](Case& c, const Value& v) {
    const std::string& given_path = std::get<std::string>(v);
    field(c) = given_path.empty()
                   ? std::filesystem::path{}
                   : std::filesystem::absolute(c.directory / given_path).lexically_normal();
  };
  p.fetch = [field](const Case& c) -> std::optional<Value> {
    const std::filesystem::path& stored = field(c);
    if (stored.empty()) {
      return std::nullopt;
    }
    return Value(stored.string());
  };
  return p;
}

template <class Enum, class Field>
Parameter choice(std::string name, Field field, std::vector<std::pair<std::string, Enum>> options,
                 Given given, std::string help) {
  Parameter p =
      make(std::move(name), ParameterType::choice, "", any(), std::move(given), std::move(help));
  for (const auto& option : options) {
    p.choices.push_back(option.first);
  }
  p.store = [field, options](Case& c, const Value& v) {
    for (const auto& option : options) {
      if (option.first == std::get<std::string>(v)) {
        field(c) = option.second;
        return;
      }
    }
    throw std::logic_error("choice parameter stored with a value not among its choices");
  };
  p.fetch = [field, options](const Case& c) -> std::optional<Value> {
    for (const auto& option : options) {
      if (option.second == field(c)) {
        return Value(option.first);
      }
    }
    throw std::logic_error("choice parameter holds an enumerator without a name");
  };
  return p;
}

const std::vector<std::pair<std::string, BodyAxis>> kBodyAxes = {
    {"x", BodyAxis::x}, {"y", BodyAxis::y}, {"z", BodyAxis::z}};

std::vector<Parameter> declare_case_schema() {
  const double psi = 6894.757293168; // Pa
  const double pi = 3.14159265358979323846;
  std::vector<Parameter> s;

  // [case]
  s.push_back(text(
      "case.description", [](auto& c) -> auto& { return c.info.description; }, defaults(""),
      "free text: what the case is for"));

  // [tank]
  s.push_back(choice<TankShape>(
      "tank.shape", [](auto& c) -> auto& { return c.tank.shape; },
      {{"cylinder", TankShape::cylinder}, {"sphere", TankShape::sphere}}, defaults("cylinder"),
      "a cylinder closed by two heads, or a sphere"));
  s.push_back(real(
      "tank.diameter", [](auto& c) -> auto& { return c.tank.diameter; }, "m", positive(),
      required(), "inside diameter of the cylinder (of the sphere)"));
  s.push_back(real(
      "tank.straight_length", [](auto& c) -> auto& { return c.tank.straight_length; }, "m",
      non_negative(), defaults(0.0),
      "inside length of the cylindrical part between the head tangent lines (0 for a sphere)"));
  s.push_back(choice<HeadKind>(
      "tank.head", [](auto& c) -> auto& { return c.tank.head; },
      {{"torispherical", HeadKind::torispherical},
       {"hemispherical", HeadKind::hemispherical},
       {"ellipsoidal", HeadKind::ellipsoidal},
       {"flat", HeadKind::flat}},
      defaults("torispherical"), "shape of both heads of a cylinder"));
  s.push_back(real(
      "tank.dish_factor", [](auto& c) -> auto& { return c.tank.dish_factor; }, "", positive(),
      defaults(1.0),
      "torispherical crown (dish) radius / diameter: ASME F&D 1.0, 10 % torispherical 1.0, "
      "Korbbogen 0.8"));
  s.push_back(real(
      "tank.knuckle_factor", [](auto& c) -> auto& { return c.tank.knuckle_factor; }, "", positive(),
      defaults(0.06),
      "torispherical knuckle radius / diameter: ASME F&D 0.06, 10 % torispherical 0.1, "
      "Korbbogen 0.154"));
  s.push_back(real(
      "tank.ellipsoidal_depth_ratio",
      [](auto& c) -> auto& { return c.tank.ellipsoidal_depth_ratio; }, "", positive(),
      defaults(0.25), "ellipsoidal head depth / diameter (a 2:1 head is 0.25)"));
  s.push_back(choice<BodyAxis>(
      "tank.axis", [](auto& c) -> auto& { return c.tank.axis; }, kBodyAxes, defaults("x"),
      "body axis the tank's axis of symmetry is parallel to"));
  s.push_back(vector3(
      "tank.centre_from_cog", [](auto& c) -> auto& { return c.tank.centre_from_cog; }, "m", any(),
      defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "tank centre (midway between the tangent lines) from O, the satellite centre of mass with "
      "the liquid at rest, body frame"));

  // [fluid]
  s.push_back(real(
      "fluid.liquid_density", [](auto& c) -> auto& { return c.fluid.liquid_density; }, "kg/m^3",
      positive(), defaults(998.0), "liquid density (water at 20 C: 998)"));
  s.push_back(real(
      "fluid.liquid_viscosity", [](auto& c) -> auto& { return c.fluid.liquid_viscosity; }, "Pa s",
      non_negative(), defaults(1.0e-3), "liquid dynamic viscosity (water at 20 C: 1.0e-3)"));
  s.push_back(real(
      "fluid.gas_density", [](auto& c) -> auto& { return c.fluid.gas_density; }, "kg/m^3",
      positive(), defaults(1.2), "ullage gas density (air: 1.2)"));
  s.push_back(real(
      "fluid.gas_viscosity", [](auto& c) -> auto& { return c.fluid.gas_viscosity; }, "Pa s",
      non_negative(), defaults(1.8e-5), "ullage gas dynamic viscosity (air: 1.8e-5)"));
  s.push_back(real(
      "fluid.surface_tension", [](auto& c) -> auto& { return c.fluid.surface_tension; }, "N/m",
      non_negative(), defaults(0.0728), "liquid-gas surface tension (water-air: 0.0728)"));
  s.push_back(real(
      "fluid.contact_angle_deg", [](auto& c) -> auto& { return c.fluid.contact_angle_deg; }, "deg",
      closed(0.0, 180.0), defaults(40.0),
      "static contact angle measured through the liquid (water on polycarbonate: 40)"));

  // [environment]
  s.push_back(vector3(
      "environment.gravity", [](auto& c) -> auto& { return c.environment.gravity; }, "m/s^2", any(),
      defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "gravity in the body frame: 0 in orbit, [0, 0, -9.81] for a 1-g bench test"));

  // [grid]
  s.push_back(real(
      "grid.cell_size", [](auto& c) -> auto& { return c.grid.cell_size; }, "m", positive(),
      required(),
      "edge of the cubic grid cells; at least 8 cells across the diameter (the SPICEsat paper: "
      "0.003)"));
  s.push_back(real(
      "grid.tiny_cell_threshold", [](auto& c) -> auto& { return c.grid.tiny_cell_threshold; }, "",
      {0.0, true, 0.5, false}, defaults(0.01),
      "cut cells whose open-volume fraction is below this are closed to the fluid (docs/mesher.md: "
      "0.01 removes at most 3e-5 of the SPICEsat tank's volume; 0 keeps the grid exact)"));

  // [initial]
  s.push_back(real(
      "initial.fill_ratio", [](auto& c) -> auto& { return c.initial.fill_ratio; }, "",
      open(0.0, 1.0), when("required unless initial.state = \"region\""),
      "liquid volume / tank volume"));
  s.push_back(choice<InitialState>(
      "initial.state", [](auto& c) -> auto& { return c.initial.state; },
      {{"settled", InitialState::settled},
       {"both_ends", InitialState::both_ends},
       {"menisci", InitialState::menisci},
       {"region", InitialState::region}},
      defaults("settled"),
      "settled: a flat surface normal to settle_direction; both_ends: gas in a slab across the "
      "tank centre normal to its axis, liquid at both ends; menisci: the zero-g equilibrium of "
      "both_ends, the gas between two spherical caps meeting the cylinder wall at "
      "fluid.contact_angle_deg (below 90); region: the liquid (or the gas) fills the part of the "
      "tank inside a given box or sphere"));
  s.push_back(vector3(
      "initial.settle_direction", [](auto& c) -> auto& { return c.initial.settle_direction; }, "",
      any(), defaults(Eigen::Vector3d(0.0, 0.0, -1.0)),
      "direction, body frame, the liquid has settled towards (state = \"settled\"); any length "
      "but 0"));
  s.push_back(choice<RegionShape>(
      "initial.region_shape", [](auto& c) -> auto& { return c.initial.region_shape; },
      {{"box", RegionShape::box}, {"sphere", RegionShape::sphere}}, defaults("box"),
      "shape of the region (state = \"region\"): a box with edges along the body axes, or a "
      "sphere"));
  s.push_back(vector3(
      "initial.region_centre", [](auto& c) -> auto& { return c.initial.region_centre; }, "m", any(),
      defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "centre of the region from the tank centre, body axes"));
  s.push_back(vector3(
      "initial.region_half_extents", [](auto& c) -> auto& { return c.initial.region_half_extents; },
      "m", positive(), when("required when initial.region_shape = \"box\""),
      "half side lengths of the box"));
  s.push_back(real(
      "initial.region_radius", [](auto& c) -> auto& { return c.initial.region_radius; }, "m",
      positive(), when("required when initial.region_shape = \"sphere\""), "radius of the sphere"));
  s.push_back(choice<Phase>(
      "initial.region_phase", [](auto& c) -> auto& { return c.initial.region_phase; },
      {{"liquid", Phase::liquid}, {"gas", Phase::gas}}, defaults("liquid"),
      "the phase inside the region; the rest of the tank holds the other"));

  // [spacecraft]
  s.push_back(matrix3(
      "spacecraft.inertia", [](auto& c) -> auto& { return c.spacecraft.inertia; }, "kg m^2",
      defaults(Eigen::Matrix3d(Eigen::Matrix3d::Identity() * 0.058)),
      "inertia tensor about O, body frame, rows [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, "
      "Izz]] (products with the minus sign included): of the dry structure, or of the satellite "
      "with the liquid frozen if inertia_includes_liquid (SPICEsat: I_sat about 0.058)"));
  s.push_back(boolean(
      "spacecraft.inertia_includes_liquid",
      [](auto& c) -> auto& { return c.spacecraft.inertia_includes_liquid; }, defaults(false),
      "true: inertia is I_sat = I_dry + J_l0, and the liquid frozen at rest (J_l0) is subtracted "
      "to get the dry structure"));
  s.push_back(real(
      "spacecraft.mass", [](auto& c) -> auto& { return c.spacecraft.mass; }, "kg", positive(),
      defaults(7.0), "mass of the dry structure with its wheels (SPICEsat: 7-8 kg in all)"));
  s.push_back(vector3(
      "spacecraft.dry_com_offset", [](auto& c) -> auto& { return c.spacecraft.dry_com_offset; },
      "m", any(),
      when("optional; when absent it follows from O being the centre of mass with the liquid at "
           "rest"),
      "centre of mass of the dry structure from O, body frame"));
  s.push_back(vector3(
      "spacecraft.initial_rate", [](auto& c) -> auto& { return c.spacecraft.initial_rate; },
      "rad/s", any(), defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "body angular velocity at t = 0, body frame"));
  s.push_back(vector3(
      "spacecraft.initial_attitude", [](auto& c) -> auto& { return c.spacecraft.initial_attitude; },
      "rad", any(), defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "attitude at t = 0 as a rotation vector (axis times angle) from the reference frame to the "
      "body frame"));
  s.push_back(real(
      "spacecraft.wheel_torque_limit",
      [](auto& c) -> auto& { return c.spacecraft.wheel_torque_limit; }, "N m", positive(),
      defaults(0.006), "torque limit of each reaction wheel (BCT XACT-50: 0.006)"));
  s.push_back(real(
      "spacecraft.wheel_momentum_limit",
      [](auto& c) -> auto& { return c.spacecraft.wheel_momentum_limit; }, "N m s", positive(),
      defaults(0.05), "momentum limit of each reaction wheel (BCT XACT-50: 0.05)"));
  s.push_back(choice<WheelModel>(
      "spacecraft.wheel_model", [](auto& c) -> auto& { return c.spacecraft.wheel_model; },
      {{"filtered", WheelModel::filtered}, {"ideal", WheelModel::ideal}}, defaults("filtered"),
      "filtered: delivered torque = (1.2 s + 0.76)/(s^2 + 2.4 s + 0.76) times the command, then "
      "saturated; ideal: the command, saturated"));
  s.push_back(vector3(
      "spacecraft.disturbance_torque",
      [](auto& c) -> auto& { return c.spacecraft.disturbance_torque; }, "N m", any(),
      defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "constant external disturbance torque, body frame"));

  // [excitation]
  s.push_back(choice<ExcitationKind>(
      "excitation.kind", [](auto& c) -> auto& { return c.excitation.kind; },
      {{"none", ExcitationKind::none},
       {"bang_stop_bang", ExcitationKind::bang_stop_bang},
       {"table", ExcitationKind::table},
       {"closed_loop", ExcitationKind::closed_loop},
       {"prescribed_rate", ExcitationKind::prescribed_rate}},
      defaults("none"),
      "none: no commanded torque; bang_stop_bang: +torque for t_dur, 0 for t_dwell, -torque for "
      "t_dur; table: wheel torque command from table_file; closed_loop: the [controller] holds "
      "controller.target_attitude; prescribed_rate: the body rate is imposed from table_file (no "
      "rigid-body dynamics)"));
  s.push_back(choice<AxisSet>(
      "excitation.axes", [](auto& c) -> auto& { return c.excitation.axes; },
      {{"x", AxisSet::x},
       {"y", AxisSet::y},
       {"z", AxisSet::z},
       {"xy", AxisSet::xy},
       {"xz", AxisSet::xz},
       {"yz", AxisSet::yz},
       {"xyz", AxisSet::xyz}},
      defaults("x"), "body axes the bang-stop-bang torque is commanded about, each with torque"));
  s.push_back(real(
      "excitation.torque", [](auto& c) -> auto& { return c.excitation.torque; }, "N m", any(),
      defaults(0.006),
      "bang torque per axis, sign included (the SPICEsat paper: 0.002 to 0.006); the wheels "
      "saturate at spacecraft.wheel_torque_limit"));
  s.push_back(real(
      "excitation.start", [](auto& c) -> auto& { return c.excitation.start; }, "s", non_negative(),
      defaults(0.0), "time the first bang starts"));
  s.push_back(real(
      "excitation.t_dur", [](auto& c) -> auto& { return c.excitation.t_dur; }, "s", positive(),
      when("required when excitation.kind = \"bang_stop_bang\""),
      "length of each bang (the SPICEsat paper: 5 to 25)"));
  s.push_back(real(
      "excitation.t_dwell", [](auto& c) -> auto& { return c.excitation.t_dwell; }, "s",
      non_negative(), when("required when excitation.kind = \"bang_stop_bang\""),
      "coast between the two bangs (the SPICEsat paper: 25 to 40)"));
  s.push_back(path(
      "excitation.table_file", ParameterType::file,
      [](auto& c) -> auto& { return c.excitation.table_file; },
      when("required when excitation.kind = \"table\" or \"prescribed_rate\""),
      "CSV with a `name [unit]` header (docs/tables.md): time [s, ms or min] and torque_x/y/z "
      "[N m, mN m or uN m] (table), or time and omega_x/y/z [rad/s or deg/s] (prescribed_rate); "
      "relative to the case directory"));

  // [controller]
  s.push_back(choice<ControllerKind>(
      "controller.kind", [](auto& c) -> auto& { return c.controller.kind; },
      {{"open_loop", ControllerKind::open_loop},
       {"pd", ControllerKind::pd},
       {"pid", ControllerKind::pid},
       {"pid_slosh_comp", ControllerKind::pid_slosh_comp}},
      defaults("open_loop"),
      "open_loop: no feedback; pd, pid: to target_attitude; pid_slosh_comp: pid minus the slosh "
      "torque predicted by the EMM in emm_model_file"));
  s.push_back(choice<ControllerTuning>(
      "controller.tuning", [](auto& c) -> auto& { return c.controller.tuning; },
      {{"gains", ControllerTuning::gains}, {"pole_placement", ControllerTuning::pole_placement}},
      defaults("pole_placement"),
      "gains: kp, ki, kd as given; pole_placement: from natural_frequency, damping_ratio and "
      "integral_pole_ratio with the spacecraft inertia"));
  s.push_back(vector3(
      "controller.kp", [](auto& c) -> auto& { return c.controller.kp; }, "N m/rad", non_negative(),
      defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "proportional gain per body axis (tuning = \"gains\")"));
  s.push_back(vector3(
      "controller.ki", [](auto& c) -> auto& { return c.controller.ki; }, "N m/(rad s)",
      non_negative(), defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "integral gain per body axis (tuning = \"gains\")"));
  s.push_back(vector3(
      "controller.kd", [](auto& c) -> auto& { return c.controller.kd; }, "N m s/rad",
      non_negative(), defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "derivative (rate) gain per body axis (tuning = \"gains\")"));
  s.push_back(real(
      "controller.natural_frequency",
      [](auto& c) -> auto& { return c.controller.natural_frequency; }, "rad/s", positive(),
      defaults(0.2),
      "natural frequency of the closed-loop pole pair (tuning = \"pole_placement\")"));
  s.push_back(real(
      "controller.damping_ratio", [](auto& c) -> auto& { return c.controller.damping_ratio; }, "",
      positive(), defaults(0.9),
      "damping ratio of the closed-loop pole pair (tuning = \"pole_placement\")"));
  s.push_back(real(
      "controller.integral_pole_ratio",
      [](auto& c) -> auto& { return c.controller.integral_pole_ratio; }, "", positive(),
      defaults(0.25),
      "real integral pole / natural_frequency (pid with tuning = \"pole_placement\")"));
  s.push_back(vector3(
      "controller.target_attitude", [](auto& c) -> auto& { return c.controller.target_attitude; },
      "rad", any(), defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "attitude to hold, as a rotation vector from the reference frame to the body frame"));
  s.push_back(path(
      "controller.emm_model_file", ParameterType::file,
      [](auto& c) -> auto& { return c.controller.emm_model_file; },
      when("required when controller.kind = \"pid_slosh_comp\""),
      "EMM model file (TOML, written by `slosh identify`), relative to the case directory"));
  s.push_back(boolean(
      "controller.governor", [](auto& c) -> auto& { return c.controller.governor; },
      defaults(false),
      "true: a reference governor keeps the wheel torque and the pad pressures inside the bounds"));
  s.push_back(real(
      "controller.governor_max_torque",
      [](auto& c) -> auto& { return c.controller.governor_max_torque; }, "N m", positive(),
      defaults(0.006), "wheel torque bound of the reference governor"));
  s.push_back(real(
      "controller.governor_max_pad_pressure",
      [](auto& c) -> auto& { return c.controller.governor_max_pad_pressure; }, "Pa", positive(),
      defaults(2000.0),
      "pad pressure bound of the reference governor, on the frozen-liquid proxy "
      "-rho (w' x r_c) . (x_pad - r_c) at the pad centres of [pads] (slosh pressure not "
      "included)"));

  // [plant]
  s.push_back(choice<PlantKind>(
      "plant.kind", [](auto& c) -> auto& { return c.plant.kind; },
      {{"cfd", PlantKind::cfd},
       {"emm", PlantKind::emm},
       {"pendulum", PlantKind::pendulum},
       {"nonlinear_emm", PlantKind::nonlinear_emm},
       {"narx", PlantKind::narx}},
      defaults("cfd"),
      "what produces the slosh loads: the VOF solver, an identified EMM, a pendulum model, or the "
      "three-axis nonlinear EMM or the polynomial NARX model `slosh campaign` fits"));
  s.push_back(path(
      "plant.model_file", ParameterType::file, [](auto& c) -> auto& { return c.plant.model_file; },
      when("required when plant.kind = \"emm\", \"pendulum\", \"nonlinear_emm\" or \"narx\""),
      "model file of the EMM, pendulum or nonlinear EMM plant (TOML) or of the NARX plant "
      "(`narx_model.csv` of `slosh campaign`; its sample step must equal run.dt_max), relative "
      "to the case directory"));

  // [sensors]
  s.push_back(real(
      "sensors.gyro_rate", [](auto& c) -> auto& { return c.sensors.gyro_rate; }, "Hz", positive(),
      defaults(100.0), "gyro sample rate (SPICEsat MSS: 100)"));
  s.push_back(real(
      "sensors.gyro_angle_random_walk",
      [](auto& c) -> auto& { return c.sensors.gyro_angle_random_walk; }, "rad/s^0.5",
      non_negative(), defaults(0.09 * pi / 180.0 / 60.0),
      "gyro angle random walk sigma_v (Epson M-G364: 0.09 deg/sqrt(h) = 2.618e-5)"));
  s.push_back(real(
      "sensors.gyro_rate_random_walk",
      [](auto& c) -> auto& { return c.sensors.gyro_rate_random_walk; }, "rad/s^1.5", non_negative(),
      defaults(0.0),
      "gyro rate random walk sigma_u; sigma_Omega^2 = sigma_v^2/dt + sigma_u^2 dt/3"));
  s.push_back(real(
      "sensors.accelerometer_rate", [](auto& c) -> auto& { return c.sensors.accelerometer_rate; },
      "Hz", positive(), defaults(100.0), "accelerometer sample rate"));
  s.push_back(real(
      "sensors.accelerometer_noise", [](auto& c) -> auto& { return c.sensors.accelerometer_noise; },
      "m/s^2", non_negative(), defaults(0.0),
      "accelerometer noise, one standard deviation per sample"));
  s.push_back(vector3(
      "sensors.accelerometer_position",
      [](auto& c) -> auto& { return c.sensors.accelerometer_position; }, "m", any(),
      defaults(Eigen::Vector3d(Eigen::Vector3d::Zero())),
      "accelerometer position from O, body frame"));
  s.push_back(real(
      "sensors.pad_rate", [](auto& c) -> auto& { return c.sensors.pad_rate; }, "Hz", positive(),
      defaults(10.0), "pressure pad sample rate (SPICEsat LSS: 10)"));
  s.push_back(real(
      "sensors.pad_noise", [](auto& c) -> auto& { return c.sensors.pad_noise; }, "Pa",
      non_negative(), defaults(0.0), "pad noise, one standard deviation per sample"));
  s.push_back(real(
      "sensors.pad_threshold", [](auto& c) -> auto& { return c.sensors.pad_threshold; }, "Pa",
      non_negative(), defaults(0.01 * psi),
      "pad activation pressure (SPICEsat LSS: 0.01 to 0.02 psi = 68.9 to 137.9 Pa)"));
  s.push_back(real(
      "sensors.pad_full_scale", [](auto& c) -> auto& { return c.sensors.pad_full_scale; }, "Pa",
      positive(), defaults(1.0 * psi), "pad pressure at the top code of the converter"));
  s.push_back(integer(
      "sensors.pad_resolution_bits", [](auto& c) -> auto& { return c.sensors.pad_resolution_bits; },
      "", closed(1.0, 24.0), defaults(std::int64_t{12}),
      "pad converter resolution (SPICEsat LSS: 12)"));
  s.push_back(integer(
      "sensors.noise_seed", [](auto& c) -> auto& { return c.sensors.noise_seed; }, "",
      closed(0.0, 2147483647.0), defaults(std::int64_t{1}),
      "seed of the sensor noise generator (same seed, same noise)"));

  // [pads]
  s.push_back(boolean(
      "pads.enabled", [](auto& c) -> auto& { return c.pads.enabled; }, defaults(true),
      "sample the pad pressures (CFD plant; out/pads.csv, out/sensors/pads.csv)"));
  s.push_back(integer(
      "pads.pads_per_strip", [](auto& c) -> auto& { return c.pads.pads_per_strip; }, "",
      closed(1.0, 10000.0), defaults(std::int64_t{16}), "pads per strip (SPICEsat: 16)"));
  s.push_back(real(
      "pads.size", [](auto& c) -> auto& { return c.pads.size; }, "m", positive(), defaults(0.005),
      "edge of a square pad on the tank surface (SPICEsat: 0.005)"));
  s.push_back(integer(
      "pads.wall_strips", [](auto& c) -> auto& { return c.pads.wall_strips; }, "",
      closed(0.0, 360.0), defaults(std::int64_t{6}),
      "strips along the straight part, equally spaced in azimuth, dividing the cylinder into "
      "sectors (SPICEsat: 6)"));
  s.push_back(real(
      "pads.wall_first_angle_deg", [](auto& c) -> auto& { return c.pads.wall_first_angle_deg; },
      "deg", closed(-360.0, 360.0), defaults(0.0),
      "azimuth of wall strip 0 about the tank axis, from the next body axis in x-y-z order (axis "
      "x: from +y towards +z)"));
  s.push_back(real(
      "pads.wall_axial_start", [](auto& c) -> auto& { return c.pads.wall_axial_start; }, "m", any(),
      defaults(-0.06),
      "axial position of the centre of pad 0 of each wall strip, from the tank centre along "
      "+axis"));
  s.push_back(real(
      "pads.wall_pitch", [](auto& c) -> auto& { return c.pads.wall_pitch; }, "m", positive(),
      defaults(0.008), "axial distance between the pad centres of a wall strip"));
  s.push_back(boolean(
      "pads.cap_strips", [](auto& c) -> auto& { return c.pads.cap_strips; }, defaults(true),
      "one strip across each head through its apex (SPICEsat: 2 end-cap strips)"));
  s.push_back(real(
      "pads.cap_angle_deg", [](auto& c) -> auto& { return c.pads.cap_angle_deg; }, "deg",
      closed(-360.0, 360.0), defaults(0.0),
      "azimuth of the cap strips' direction, measured like wall_first_angle_deg"));
  s.push_back(real(
      "pads.cap_pitch", [](auto& c) -> auto& { return c.pads.cap_pitch; }, "m", positive(),
      defaults(0.005),
      "arc length on the head between the pad centres of a cap strip (centred on the apex)"));

  // [run]
  s.push_back(real(
      "run.duration", [](auto& c) -> auto& { return c.run.duration; }, "s", positive(), required(),
      "simulated time"));
  s.push_back(real(
      "run.dt_max", [](auto& c) -> auto& { return c.run.dt_max; }, "s", positive(),
      defaults(1.0e-3), "largest time step; the CFL and capillary limits may take smaller ones"));
  s.push_back(real(
      "run.cfl", [](auto& c) -> auto& { return c.run.cfl; }, "", {0.0, false, 0.5, true},
      defaults(0.3),
      "Courant number limit of the advection (the split VOF sweeps stay bounded up to 0.5)"));
  s.push_back(integer(
      "run.threads", [](auto& c) -> auto& { return c.run.threads; }, "", closed(0.0, 1024.0),
      defaults(std::int64_t{0}), "OpenMP threads; 0: the OpenMP default (OMP_NUM_THREADS)"));
  s.push_back(real(
      "run.checkpoint_interval", [](auto& c) -> auto& { return c.run.checkpoint_interval; }, "s",
      non_negative(), defaults(0.0), "simulated time between checkpoints; 0: none"));
  s.push_back(integer(
      "run.coupling_iterations", [](auto& c) -> auto& { return c.run.coupling_iterations; }, "",
      closed(0.0, 50.0), defaults(std::int64_t{1}),
      "extra rigid-body/plant passes per coupling step (0: one pass, the slosh load at t + dt "
      "extrapolated from the last two steps, second order; 1: trapezoidal, second order; more "
      "converge the added-mass coupling of the pendulum plant)"));

  // [output]
  s.push_back(path(
      "output.directory", ParameterType::directory,
      [](auto& c) -> auto& { return c.output.directory; }, defaults("out"),
      "where the outputs go, relative to the case directory (created if needed)"));
  s.push_back(real(
      "output.history_interval", [](auto& c) -> auto& { return c.output.history_interval; }, "s",
      non_negative(), defaults(0.01), "simulated time between history.csv rows; 0: every step"));
  s.push_back(real(
      "output.vtk_interval", [](auto& c) -> auto& { return c.output.vtk_interval; }, "s",
      non_negative(), defaults(0.0), "simulated time between VTK field files; 0: none"));
  return s;
}

} // namespace

const std::vector<Section>& case_sections() {
  static const std::vector<Section> sections = {
      {"case", "about the case"},
      {"tank", "tank geometry (inside dimensions) and placement in the body frame"},
      {"fluid", "liquid and ullage gas properties"},
      {"environment", "the acceleration field"},
      {"grid", "the Cartesian cut-cell grid"},
      {"initial", "the liquid at t = 0"},
      {"spacecraft", "the dry structure and its reaction wheels"},
      {"excitation", "what drives the spacecraft"},
      {"controller", "attitude control"},
      {"plant", "what produces the slosh loads"},
      {"sensors", "measurement suites: MSS gyro and accelerometer, LSS pressure pads"},
      {"pads", "placement of the LSS pressure pads on the tank wall"},
      {"run", "time stepping"},
      {"output", "what is written where"},
  };
  return sections;
}

const std::vector<Parameter>& case_schema() {
  static const std::vector<Parameter> schema = declare_case_schema();
  return schema;
}

const Parameter* find_parameter(const std::string& dotted_name) {
  for (const Parameter& p : case_schema()) {
    if (p.name == dotted_name) {
      return &p;
    }
  }
  return nullptr;
}

} // namespace sloshkit::cli
