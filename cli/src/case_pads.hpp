#pragma once
// The pressure pads of a case's [pads] on its tank (vof::make_pad_layout): what `slosh run` samples
// and what the report's pad map draws.

#include "sloshkit/cli/case.hpp"
#include "sloshkit/mesher/tank.hpp"
#include "sloshkit/vof_solver/pad_pressures.hpp"

#include <vector>

namespace sloshkit::cli {

/// The pads of [pads] on `tank` (InputError naming the case file when a strip leaves its wall
/// part).
std::vector<vof::PadPatch> pads_of_case(const Case& the_case, const mesher::Tank& tank);

} // namespace sloshkit::cli
