#pragma once
// The interface facets of cut cells clipped at the tank wall, for the pictures. A PLIC facet is the
// plane's section of the whole cell cube, so in a cell the wall cuts it can reach past the wall by
// up to a cell. Each facet with a vertex outside the tank is clipped (Sutherland & Hodgman 1974) by
// the wall's tangent plane at the wall point nearest its centroid; for a convex wall the plane
// lies outside the tank, and what remains is outside by at most the sagitta s^2 / (2 R_c) over
// the facet's extent s (R_c the wall's radius of curvature: 0.4 mm for a 6 mm facet in a 45 mm
// radius cylinder).

#include "report/interface_snapshots.hpp"

#include "sloshkit/mesher/tank.hpp"

namespace sloshkit::cli::report {

/// Clips every facet of `snapshot` at the wall of `tank`; facets wholly outside are removed.
void clip_facets_to_wall(InterfaceSnapshot& snapshot, const mesher::Tank& tank);

} // namespace sloshkit::cli::report
