// The controller of a case (case_controller.hpp).
#include "case_controller.hpp"

#include "case_pads.hpp"
#include "model_file.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/coupling/rigid_body.hpp"
#include "sloshkit/vof_solver/pad_pressures.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace sloshkit::cli {
namespace {

coupling::PidGains gains_of_case(const ControllerSpec& c, const Eigen::Matrix3d& inertia) {
  const bool integral = c.kind == ControllerKind::pid || c.kind == ControllerKind::pid_slosh_comp;
  if (c.tuning == ControllerTuning::gains) {
    return {c.kp, c.kd, integral ? c.ki : Eigen::Vector3d(Eigen::Vector3d::Zero())};
  }
  return coupling::place_poles(inertia, c.natural_frequency, c.damping_ratio,
                               integral ? c.integral_pole_ratio : 0.0);
}

std::unique_ptr<coupling::Controller> no_torque() {
  return std::make_unique<coupling::OpenLoopController>(
      [](double) { return Eigen::Vector3d(Eigen::Vector3d::Zero()); });
}

} // namespace

coupling::SecondOrderTransferFunction ideal_wheel_prediction_filter() {
  constexpr double natural_frequency = 100.0; // rad/s
  constexpr double squared = natural_frequency * natural_frequency;
  return {0.0, squared, 2.0 * natural_frequency, squared};
}

std::unique_ptr<coupling::Controller>
controller_of_case(const Case& the_case, const mesher::Tank& tank, const Eigen::Matrix3d& inertia,
                   double controller_period, const TableReader& read_table) {
  const ExcitationSpec& e = the_case.excitation;
  switch (e.kind) {
  case ExcitationKind::none:
  case ExcitationKind::prescribed_rate:
    return no_torque();
  case ExcitationKind::bang_stop_bang: {
    const Eigen::Vector3d mask = axis_mask(e.axes);
    coupling::BangStopBang slew;
    slew.torque = e.torque;
    slew.duration = e.t_dur.value_or(0.0);
    slew.dwell = e.t_dwell.value_or(0.0);
    slew.start_time = e.start;
    slew.axes = {mask.x() > 0.0, mask.y() > 0.0, mask.z() > 0.0};
    slew.validate();
    return std::make_unique<coupling::OpenLoopController>([slew](double t) { return slew.at(t); });
  }
  case ExcitationKind::table: {
    coupling::VectorTable rows =
        read_table(e.table_file, "excitation.table_file", coupling::kTorqueTable);
    try {
      const coupling::TorqueTable table(std::move(rows.times), std::move(rows.values));
      return std::make_unique<coupling::OpenLoopController>(
          [table](double t) { return table.at(t); });
    } catch (const std::invalid_argument& error) {
      throw InputError(e.table_file.string() + ": " + error.what());
    }
  }
  case ExcitationKind::closed_loop:
    break;
  }
  const ControllerSpec& c = the_case.controller;
  if (c.kind == ControllerKind::open_loop) {
    return no_torque();
  }
  const coupling::PidGains gains = gains_of_case(c, inertia);
  const Eigen::Quaterniond target = coupling::from_rotation_vector(c.target_attitude);
  if (c.kind == ControllerKind::pid_slosh_comp) {
    if (c.governor) {
      throw InputError(the_case.file.string() +
                       ": controller.governor = true with controller.kind = \"pid_slosh_comp\" is "
                       "not available; use pd or pid with the governor");
    }
    return std::make_unique<coupling::SloshCompensatedController>(gains, target,
                                                                  read_emm_model(c.emm_model_file));
  }
  if (c.governor) {
    coupling::ReferenceGovernorParams p;
    p.torque_limit = c.governor_max_torque;
    p.sample_period = controller_period;
    p.inertia_diagonal = inertia.diagonal();
    if (the_case.spacecraft.wheel_model == WheelModel::ideal) {
      p.wheel_filter = ideal_wheel_prediction_filter();
    }
    if (the_case.pads.enabled) {
      // The pad-pressure bound acts on the frozen-liquid proxy at the pad centres
      // (coupling/controller.hpp), with any plant.
      std::vector<Eigen::Vector3d> centres;
      for (const vof::PadPatch& pad : pads_of_case(the_case, tank)) {
        centres.push_back(vof::surface_position(tank, pad.centre));
      }
      p.pad_pressure_bound = c.governor_max_pad_pressure;
      p.pad_pressure_gains = coupling::frozen_liquid_pad_gains(centres, tank.spec().centre,
                                                               the_case.fluid.liquid_density);
    }
    return std::make_unique<coupling::ReferenceGovernor>(gains, target, p);
  }
  return std::make_unique<coupling::AttitudePidController>(gains, target);
}

} // namespace sloshkit::cli
