#pragma once
// The controller of a case: open loop for the excitations that prescribe the torque (none, a
// bang-stop-bang, a torque table) or the rate, else [controller] (pd, pid, pid_slosh_comp, the
// reference governor) on the gyro's samples (docs/coupling.md, "Controllers").

#include "sloshkit/cli/case.hpp"
#include "sloshkit/coupling/controller.hpp"
#include "sloshkit/coupling/manoeuvre.hpp"
#include "sloshkit/mesher/tank.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace sloshkit::cli {

/// Reads a CSV table of `kind` that a case names (`what`: its key, for the messages); `slosh run`
/// passes its reader, which throws InputError for a missing or malformed file.
using TableReader =
    std::function<coupling::VectorTable(const std::filesystem::path& file, const std::string& what,
                                        const coupling::VectorTableKind& kind)>;

/// The filter that stands for an ideal wheel in the reference governor's prediction, which needs a
/// second-order wheel model: H(s) = w_n^2 / (s^2 + 2 w_n s + w_n^2) with w_n = 100 rad/s,
/// critically damped (a double pole at -100 rad/s, unit DC gain, no overshoot). Its lag, 2 / w_n =
/// 20 ms, is 1/250 of the 5 s time constant of the default closed-loop pole pair
/// (controller.natural_frequency = 0.2 rad/s), so the prediction sees the command delivered as the
/// ideal wheel delivers it.
coupling::SecondOrderTransferFunction ideal_wheel_prediction_filter();

/// The controller of the case. `inertia`: I_sat (pole placement, the governor's prediction);
/// `controller_period`: the governor's sample period, s; `tank`: the case's tank, for the pads of
/// the governor's pad-pressure bound.
std::unique_ptr<coupling::Controller>
controller_of_case(const Case& the_case, const mesher::Tank& tank, const Eigen::Matrix3d& inertia,
                   double controller_period, const TableReader& read_table);

} // namespace sloshkit::cli
