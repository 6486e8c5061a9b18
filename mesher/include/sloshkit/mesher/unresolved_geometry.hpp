#pragma once
// The tank geometry cannot be integrated on the grid: an adaptive cut-cell or fill integral used
// its whole evaluation budget without reaching its tolerance. The integrand then varies on a scale
// far below the cell (a head a few micrometres deep, a knuckle of a hundred-kilometre dish) or is
// round-off noise at the tolerance; bisecting on would take up to 2^40 evaluations. Thrown by
// build_cut_cell_grid, initial_liquid_fraction and the fill-volume functions.

#include <stdexcept>

namespace sloshkit::mesher {

class UnresolvedGeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

} // namespace sloshkit::mesher
