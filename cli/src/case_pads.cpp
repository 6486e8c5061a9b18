// The pads of a case (case_pads.hpp).
#include "case_pads.hpp"

#include "sloshkit/cli/input_error.hpp"

#include <stdexcept>

namespace sloshkit::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;

} // namespace

std::vector<vof::PadPatch> pads_of_case(const Case& the_case, const mesher::Tank& tank) {
  const PadsSpec& p = the_case.pads;
  vof::PadLayout layout;
  layout.pads_per_strip = p.pads_per_strip;
  layout.size = p.size;
  layout.wall_strips = p.wall_strips;
  layout.wall_first_angle = p.wall_first_angle_deg * kPi / 180.0;
  layout.wall_axial_start = p.wall_axial_start;
  layout.wall_pitch = p.wall_pitch;
  layout.cap_strips = p.cap_strips;
  layout.cap_angle = p.cap_angle_deg * kPi / 180.0;
  layout.cap_pitch = p.cap_pitch;
  try {
    return vof::make_pad_layout(tank, layout);
  } catch (const std::invalid_argument& e) {
    throw InputError(the_case.file.string() + ": [pads]: " + e.what() +
                     " (the defaults are the SPICEsat layout: adjust [pads] to the tank, or set "
                     "pads.enabled = false)");
  }
}

} // namespace sloshkit::cli
