// The rules between keys of a case: what a single key's type and range cannot say. Each rule is
// written once, as its sentence for the documentation (`slosh schema --markdown`) next to the
// check that enforces it. Tank geometry (ASME flanged and dished head, docs/benchmarks.md section
// 6): with R = D/2, crown radius L = dish_factor D and knuckle radius r = knuckle_factor D, the
// head exists only for r < R <= L, and its depth h = L - sqrt((L - r)^2 - (R - r)^2) then stays
// below R.
#include "case_loading.hpp"
#include "sloshkit/cli/case_schema.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/coupling/sensors.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <utility>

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

// The bound on a run's work and outputs. Steps: the EMM plant, the cheapest, takes about 7 us per
// coupling step (cases/spicesat-emm-x: 1e4 steps in 0.071 s), so 1e9 steps are two hours of the
// cheapest plant and far more than any CFD run can take; the shipped cases take 1e4. Records:
// the history and the sensor samples go to their files as the run goes (record_streams.hpp) and
// hold no memory during the run, but `slosh identify`, `report` and `sizing` read those files
// whole; 2 GB of records, counted at the sizes of their records in memory, is a history.csv of
// about 2 GB (434 bytes a row), which those commands can still hold on a 16 GB workstation.
constexpr double kMaxSteps = 1e9;
constexpr double kMaxRecordBytes = 2e9;
const std::string kMaxStepsText = "1e9";
const std::string kMaxRecordText = "2 GB";

/// The columns of history.csv, counted on the header that the run writes.
int history_columns() {
  std::ostringstream header;
  coupling::write_history_csv(header, {});
  const std::string text = header.str();
  return 1 + static_cast<int>(std::count(text.begin(), text.end(), ','));
}

/// One kind of record a run keeps: their bytes, and the key that sets how many there are.
struct RecordCount {
  double bytes = 0.0;
  std::string key;
};

/// Fails when the case's run exceeds the bound above, naming the figures; the location is the
/// key that sets the largest count.
void check_run_work(const RuleContext& r) {
  const Case& c = r.c();
  // The last step is shortened to end at run.duration (coupled_simulation.cpp).
  const double steps = std::ceil(c.run.duration / c.run.dt_max - 1e-9);
  const std::string steps_key = r.given("run.dt_max") ? "run.dt_max" : "run.duration";
  const double history_steps = std::max(1.0, std::round(c.output.history_interval / c.run.dt_max));
  const bool pads = c.pads.enabled && c.plant.kind == PlantKind::cfd;
  const double pad_count =
      pads ? c.pads.pads_per_strip * (c.pads.wall_strips + (c.pads.cap_strips ? 2.0 : 0.0)) : 0.0;
  const double pad_values = pad_count > 0.0 ? 8.0 * pad_count : 0.0;
  // A sensor samples at most once per coupling step.
  const auto samples = [&](double rate) {
    return std::min(steps, std::floor(c.run.duration * rate)) + 1.0;
  };
  std::vector<RecordCount> records;
  const double rows = std::floor(steps / history_steps) + 1.0;
  records.push_back(
      {rows * (sizeof(coupling::HistoryRow) + sizeof(coupling::PadSample) + pad_values),
       r.given("output.history_interval") ? "output.history_interval" : steps_key});
  const double gyro = samples(c.sensors.gyro_rate);
  records.push_back({gyro * sizeof(coupling::SensorSample), "sensors.gyro_rate"});
  const double accelerometer = samples(c.sensors.accelerometer_rate);
  records.push_back({accelerometer * sizeof(coupling::SensorSample), "sensors.accelerometer_rate"});
  if (pads) {
    const double pad = samples(c.sensors.pad_rate);
    records.push_back({pad * (sizeof(coupling::PadSample) + pad_values), "sensors.pad_rate"});
  }
  double bytes = 0.0;
  const RecordCount* largest = &records.front();
  for (const RecordCount& record : records) {
    bytes += record.bytes;
    if (record.bytes > largest->bytes) {
      largest = &record;
    }
  }
  const std::string held =
      "a history of ~" + number_short(rows) + " rows x " + std::to_string(history_columns()) +
      " columns and " + number_short(gyro + accelerometer) + " gyro and accelerometer samples, ~" +
      number_short(bytes / 1e9) + " GB of records to write";
  if (steps > kMaxSteps) {
    r.fail(steps_key, r.value("run.duration") + " / " + r.value("run.dt_max") + " = " +
                          number_short(steps) + " coupling steps, with " + held +
                          "; allowed: at most " + kMaxStepsText + " steps and " + kMaxRecordText +
                          " of records (a shorter run.duration or a longer run.dt_max)");
  }
  // After the bound on steps, which a tiny run.dt_max trips first.
  if (const std::string problem = history_interval_problem(c); !problem.empty()) {
    r.fail("output.history_interval", problem);
  }
  const std::vector<std::pair<std::string, double>> rates = {
      {"sensors.gyro_rate", c.sensors.gyro_rate},
      {"sensors.accelerometer_rate", c.sensors.accelerometer_rate},
      {"sensors.pad_rate", pads ? c.sensors.pad_rate : 0.0}};
  for (const auto& [key, rate] : rates) {
    const double instants = c.run.duration * rate;
    if (instants > kMaxSteps) {
      r.fail(key, r.value(key) + " over " + r.value("run.duration") + " is " +
                      number_short(instants) + " sample instants; allowed: at most " +
                      kMaxStepsText +
                      " (the sample clock steps through each instant; it samples "
                      "at most once per coupling step, so a rate above 1 / run.dt_max = " +
                      number_short(1.0 / c.run.dt_max) + " Hz adds no samples)");
    }
  }
  if (bytes > kMaxRecordBytes) {
    const std::string run = r.value("run.duration") + " and " + r.value("run.dt_max");
    const bool run_key = largest->key == "run.duration" || largest->key == "run.dt_max";
    r.fail(largest->key, (run_key ? run : r.value(largest->key) + " with " + run) + " gives " +
                             held + "; allowed: at most " + kMaxRecordText +
                             " of records (a shorter run.duration, a longer "
                             "output.history_interval or lower sensor rates)");
  }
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
      {"`plant.kind = \"emm\"`, `\"pendulum\"`, `\"nonlinear_emm\"` or `\"narx\"` requires "
       "`plant.model_file`.",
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
      {"The run's work and memory are bounded before it starts: at most " + kMaxStepsText +
           " coupling steps (`run.duration` / `run.dt_max`), at most " + kMaxStepsText +
           " sample instants per sensor (`run.duration` x its rate: the sample clock steps "
           "through each), and at most " +
           kMaxRecordText +
           " of records written (the history rows, one per `output.history_interval`, and the "
           "sensor samples, counted at their sizes in memory: the commands that read the files "
           "hold them whole).",
       [](const RuleContext& r) { check_run_work(r); }},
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
