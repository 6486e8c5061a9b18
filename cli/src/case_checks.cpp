// The rules between keys of a case: what a single key's type and range cannot say. Each rule is
// written once, as its sentence for the documentation (`slosh schema --markdown`) next to the
// check that enforces it. Tank geometry (ASME flanged and dished head, docs/benchmarks.md section
// 6): with R = D/2, crown radius L = dish_factor D and knuckle radius r = knuckle_factor D, the
// head exists only for r < R <= L, and its depth h = L - sqrt((L - r)^2 - (R - r)^2) then stays
// below R.
#include "case_loading.hpp"
#include "sloshkit/cli/case_schema.hpp"
#include "sloshkit/cli/input_error.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <functional>

namespace sloshkit::cli {
namespace {

/// Cells of a grid with one layer of padding around the tank's bounding box.
double estimated_cells(const TankSpec& tank, double cell_size);

class RuleContext {
 public:
  RuleContext(const Case& c, const KeyPositions& positions) : case_(c), positions_(positions) {}

  const Case& c() const { return case_; }

  /// "tank.dish_factor = 0.4", with " (default)" when the key was not written.
  std::string value(const std::string& name) const {
    const Parameter* p = find_parameter(name);
    const std::optional<Value> v = p->fetch(case_);
    std::string text = name + " = " + (v ? format_value(*v) : "(not given)");
    if (v && !p->unit.empty()) {
      text += " " + p->unit;
    }
    if (positions_.count(name) == 0 && v) {
      text += " (default)";
    }
    return text;
  }

  bool given(const std::string& name) const { return positions_.count(name) != 0; }

  /// Fails at the position of `name` (the file alone when it was not written).
  [[noreturn]] void fail(const std::string& name, const std::string& message) const {
    const auto found = positions_.find(name);
    std::optional<SourcePosition> where;
    if (found != positions_.end()) {
      where = found->second;
    }
    throw InputError(at(case_.file, where) + ": " + message);
  }

 private:
  const Case& case_;
  const KeyPositions& positions_;
};

std::string number(double x) {
  return format_value(Value(x));
}

/// Three significant digits (a rule's arithmetic, not a key's value).
std::string number_short(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

struct Rule {
  std::string description;
  std::function<void(const RuleContext&)> check;
};

const std::vector<Rule>& rules() {
  static const std::vector<Rule> all = {
      {"`tank.shape = \"sphere\"` has no straight part: `tank.straight_length` must be 0.",
       [](const RuleContext& r) {
         if (r.c().tank.shape == TankShape::sphere && r.c().tank.straight_length != 0.0) {
           r.fail("tank.straight_length", r.value("tank.straight_length") +
                                              " but tank.shape = \"sphere\" has no straight part; "
                                              "allowed: 0");
         }
       }},
      {"Torispherical heads: the knuckle radius must be smaller than the dish radius "
       "(`tank.knuckle_factor` < `tank.dish_factor`).",
       [](const RuleContext& r) {
         const TankSpec& t = r.c().tank;
         if (t.shape == TankShape::cylinder && t.head == HeadKind::torispherical &&
             !(t.knuckle_factor < t.dish_factor)) {
           r.fail("tank.knuckle_factor",
                  r.value("tank.knuckle_factor") + " is not smaller than " +
                      r.value("tank.dish_factor") +
                      ": the knuckle radius must be smaller than the dish radius; allowed: "
                      "knuckle_factor < " +
                      number(t.dish_factor));
         }
       }},
      {"Torispherical heads: the knuckle radius must be smaller than the tank radius "
       "(`tank.knuckle_factor` < 0.5).",
       [](const RuleContext& r) {
         const TankSpec& t = r.c().tank;
         if (t.shape == TankShape::cylinder && t.head == HeadKind::torispherical &&
             !(t.knuckle_factor < 0.5)) {
           r.fail("tank.knuckle_factor",
                  r.value("tank.knuckle_factor") + " makes the knuckle radius (" +
                      number(t.knuckle_factor * t.diameter) +
                      " m) not smaller than the tank radius (" + number(0.5 * t.diameter) +
                      " m); allowed: knuckle_factor < 0.5");
         }
       }},
      {"No head may be deeper than the tank radius: torispherical `tank.dish_factor` >= 0.5 "
       "(a dish radius below the tank radius cannot close the cylinder), ellipsoidal "
       "`tank.ellipsoidal_depth_ratio` <= 0.5.",
       [](const RuleContext& r) {
         const TankSpec& t = r.c().tank;
         if (t.shape != TankShape::cylinder) {
           return;
         }
         if (t.head == HeadKind::torispherical && !(t.dish_factor >= 0.5)) {
           r.fail("tank.dish_factor",
                  r.value("tank.dish_factor") + " makes the dish radius (" +
                      number(t.dish_factor * t.diameter) + " m) smaller than the tank radius (" +
                      number(0.5 * t.diameter) +
                      " m), so the head would be deeper than the tank radius; allowed: "
                      "dish_factor >= 0.5");
         }
         if (t.head == HeadKind::ellipsoidal && !(t.ellipsoidal_depth_ratio <= 0.5)) {
           r.fail("tank.ellipsoidal_depth_ratio",
                  r.value("tank.ellipsoidal_depth_ratio") + " makes the head " +
                      number(t.ellipsoidal_depth_ratio * t.diameter) +
                      " m deep, deeper than the tank radius (" + number(0.5 * t.diameter) +
                      " m); allowed: ellipsoidal_depth_ratio <= 0.5");
         }
       }},
      {"The grid must resolve the tank: at least 8 cells across `tank.diameter`.",
       [](const RuleContext& r) {
         const double across = r.c().tank.diameter / r.c().grid.cell_size;
         if (across < 8.0) {
           r.fail("grid.cell_size",
                  r.value("grid.cell_size") + " gives " + number(std::round(across * 100) / 100) +
                      " cells across the tank diameter " + number(r.c().tank.diameter) +
                      " m, too coarse to resolve the tank; allowed: at most " +
                      number(r.c().tank.diameter / 8.0) + " m (8 cells across the diameter)");
         }
       }},
      {"The grid may hold at most 50 million cells.",
       [](const RuleContext& r) {
         const double cells = estimated_cells(r.c().tank, r.c().grid.cell_size);
         if (cells > 5.0e7) {
           char count[32];
           std::snprintf(count, sizeof count, "%.2g", cells);
           r.fail("grid.cell_size", r.value("grid.cell_size") + " gives about " + count +
                                        " cells; allowed: at most 5e7 cells");
         }
       }},
      {"`initial.fill_ratio` is required unless `initial.state = \"region\"`, and must be left "
       "out for a region (the region sets the liquid volume).",
       [](const RuleContext& r) {
         const bool region = r.c().initial.state == InitialState::region;
         if (!region && !r.c().initial.fill_ratio) {
           r.fail("initial.state", "missing key 'initial.fill_ratio' (required for " +
                                       r.value("initial.state") +
                                       "); allowed: a real number in (0, 1)");
         }
         if (region && r.c().initial.fill_ratio) {
           r.fail("initial.fill_ratio",
                  r.value("initial.fill_ratio") +
                      " is not used with initial.state = \"region\" (the region sets the liquid "
                      "volume); remove it");
         }
       }},
      {"`initial.state = \"region\"` requires `initial.region_half_extents` for "
       "`initial.region_shape = \"box\"` and `initial.region_radius` for `\"sphere\"`.",
       [](const RuleContext& r) {
         const InitialSpec& initial = r.c().initial;
         if (initial.state != InitialState::region) {
           return;
         }
         const bool box = initial.region_shape == RegionShape::box;
         const char* needed = box ? "initial.region_half_extents" : "initial.region_radius";
         if (!r.given(needed)) {
           r.fail("initial.region_shape",
                  "missing key '" + std::string(needed) + "' (required for " +
                      r.value("initial.state") + " and " + r.value("initial.region_shape") +
                      "); allowed: " + find_parameter(needed)->describe_allowed());
         }
       }},
      {"`initial.settle_direction` must not be the zero vector.",
       [](const RuleContext& r) {
         if (r.c().initial.settle_direction.norm() == 0.0) {
           r.fail("initial.settle_direction", r.value("initial.settle_direction") +
                                                  " has no direction; allowed: any vector "
                                                  "but [0.0, 0.0, 0.0]");
         }
       }},
      {"`excitation.kind = \"bang_stop_bang\"` requires `excitation.t_dur` and "
       "`excitation.t_dwell`.",
       [](const RuleContext& r) {
         if (r.c().excitation.kind != ExcitationKind::bang_stop_bang) {
           return;
         }
         for (const char* name : {"excitation.t_dur", "excitation.t_dwell"}) {
           if (!r.given(name)) {
             r.fail("excitation.kind", "missing key '" + std::string(name) + "' (required for " +
                                           r.value("excitation.kind") + "); allowed: " +
                                           find_parameter(name)->describe_allowed());
           }
         }
       }},
      {"`excitation.kind = \"table\"` or `\"prescribed_rate\"` requires `excitation.table_file`.",
       [](const RuleContext& r) {
         const ExcitationKind kind = r.c().excitation.kind;
         if ((kind == ExcitationKind::table || kind == ExcitationKind::prescribed_rate) &&
             r.c().excitation.table_file.empty()) {
           r.fail("excitation.kind", "missing key 'excitation.table_file' (required for " +
                                         r.value("excitation.kind") +
                                         "); allowed: the path of an existing CSV file");
         }
       }},
      {"`excitation.kind = \"closed_loop\"` requires a `controller.kind` other than "
       "`\"open_loop\"`.",
       [](const RuleContext& r) {
         if (r.c().excitation.kind == ExcitationKind::closed_loop &&
             r.c().controller.kind == ControllerKind::open_loop) {
           r.fail("controller.kind", r.value("controller.kind") +
                                         " cannot close the loop of excitation.kind = "
                                         "\"closed_loop\"; allowed: \"pd\", \"pid\", "
                                         "\"pid_slosh_comp\"");
         }
       }},
      {"`controller.kind = \"pid_slosh_comp\"` requires `controller.emm_model_file`.",
       [](const RuleContext& r) {
         if (r.c().controller.kind == ControllerKind::pid_slosh_comp &&
             r.c().controller.emm_model_file.empty()) {
           r.fail("controller.kind", "missing key 'controller.emm_model_file' (required for " +
                                         r.value("controller.kind") +
                                         "); allowed: the path of an existing EMM model file");
         }
       }},
      {"`plant.kind = \"emm\"` or `\"pendulum\"` requires `plant.model_file`.",
       [](const RuleContext& r) {
         if (r.c().plant.kind != PlantKind::cfd && r.c().plant.model_file.empty()) {
           r.fail("plant.kind", "missing key 'plant.model_file' (required for " +
                                    r.value("plant.kind") +
                                    "); allowed: the path of an existing model file");
         }
       }},
      {"`spacecraft.inertia` must be a physical inertia tensor: symmetric, with positive "
       "principal moments that satisfy the triangle inequality (each at most the sum of the "
       "other two).",
       [](const RuleContext& r) {
         const Eigen::Matrix3d& inertia = r.c().spacecraft.inertia;
         const double scale = inertia.cwiseAbs().maxCoeff();
         if (!((inertia - inertia.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale)) {
           r.fail("spacecraft.inertia",
                  r.value("spacecraft.inertia") + " is not symmetric; allowed: a symmetric tensor");
         }
         const Eigen::Vector3d moments =
             Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia, Eigen::EigenvaluesOnly)
                 .eigenvalues();
         const double total = moments.sum();
         if (!(moments.minCoeff() > 0.0) || !(2.0 * moments.maxCoeff() <= total * (1 + 1e-12))) {
           r.fail("spacecraft.inertia",
                  r.value("spacecraft.inertia") + " has principal moments " +
                      format_value(Value(Eigen::Vector3d(moments))) +
                      "; allowed: all positive, each at most the sum of the other two");
         }
       }},
      {"The coupling step must resolve the rotation (the slosh load is held explicit over a "
       "step, so the spacecraft may turn only a little in one): with I_min the smallest "
       "principal moment of `spacecraft.inertia`, the peak rate w = |`spacecraft.initial_rate`| "
       "+ (sqrt(3) `spacecraft.wheel_momentum_limit` + |`spacecraft.disturbance_torque`| "
       "`run.duration`) / I_min and the peak torque T = sqrt(3) `spacecraft.wheel_torque_limit` "
       "+ |`spacecraft.disturbance_torque`| must turn it by at most 0.1 rad per `run.dt_max` "
       "(w dt + T dt^2 / (2 I_min) <= 0.1 rad). Not applied to `excitation.kind = "
       "\"prescribed_rate\"`.",
       [](const RuleContext& r) {
         const SpacecraftSpec& s = r.c().spacecraft;
         if (r.c().excitation.kind == ExcitationKind::prescribed_rate) {
           return;
         }
         const double smallest_moment =
             Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s.inertia, Eigen::EigenvaluesOnly)
                 .eigenvalues()
                 .minCoeff();
         const double dt = r.c().run.dt_max;
         const double disturbance = s.disturbance_torque.stableNorm();
         const double from_rate = s.initial_rate.stableNorm() * dt;
         const double from_momentum =
             (std::sqrt(3.0) * s.wheel_momentum_limit + disturbance * r.c().run.duration) /
             smallest_moment * dt;
         const double from_torque = (std::sqrt(3.0) * s.wheel_torque_limit + disturbance) * dt *
                                    dt / (2.0 * smallest_moment);
         const double turn = from_rate + from_momentum + from_torque;
         if (turn <= 0.1) {
           return;
         }
         const char* key = from_rate >= std::max(from_momentum, from_torque)
                               ? "spacecraft.initial_rate"
                           : from_torque >= from_momentum ? "spacecraft.wheel_torque_limit"
                                                          : "spacecraft.wheel_momentum_limit";
         if (disturbance > 0.0 && std::string(key) != "spacecraft.initial_rate" &&
             disturbance >= std::sqrt(3.0) * s.wheel_torque_limit) {
           key = "spacecraft.disturbance_torque";
         }
         r.fail(key, r.value(key) + " lets the spacecraft turn by up to " + number_short(turn) +
                         " rad in one " + r.value("run.dt_max") + " step (from the initial rate " +
                         number_short(from_rate) + ", the wheel momentum and disturbance " +
                         number_short(from_momentum) + ", the torque " + number_short(from_torque) +
                         "); allowed: at most 0.1 rad per step (a smaller value or run.dt_max)");
       }},
      {"`run.dt_max` must not exceed `run.duration`.",
       [](const RuleContext& r) {
         if (r.c().run.dt_max > r.c().run.duration) {
           r.fail("run.dt_max", r.value("run.dt_max") + " is longer than " +
                                    r.value("run.duration") + "; allowed: at most " +
                                    number(r.c().run.duration) + " s");
         }
       }},
      {"`sensors.pad_threshold` must be below `sensors.pad_full_scale`.",
       [](const RuleContext& r) {
         if (!(r.c().sensors.pad_threshold < r.c().sensors.pad_full_scale)) {
           r.fail("sensors.pad_threshold", r.value("sensors.pad_threshold") + " is not below " +
                                               r.value("sensors.pad_full_scale") + "; allowed: < " +
                                               number(r.c().sensors.pad_full_scale) + " Pa");
         }
       }},
  };
  return all;
}

double estimated_cells(const TankSpec& tank, double cell_size) {
  const double length = tank.shape == TankShape::sphere
                            ? tank.diameter
                            : tank.straight_length + 2.0 * 0.5 * tank.diameter;
  const double across = tank.diameter / cell_size + 2.0;
  return (length / cell_size + 2.0) * across * across;
}

} // namespace

const std::vector<std::string>& case_rules() {
  static const std::vector<std::string> descriptions = [] {
    std::vector<std::string> out;
    for (const Rule& rule : rules()) {
      out.push_back(rule.description);
    }
    return out;
  }();
  return descriptions;
}

void check_case_rules(const Case& the_case, const KeyPositions& positions) {
  const RuleContext context(the_case, positions);
  for (const Rule& rule : rules()) {
    rule.check(context);
  }
}

} // namespace sloshkit::cli
