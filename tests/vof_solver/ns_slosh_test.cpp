// The first slosh mode of an upright cylinder at the demanded 16 cells
// per radius (f1 within 1 % of 3.109 Hz, wall-force amplitude within 5 % of the modal-mass
// formula), and at 8 cells per radius with the tolerances justified in docs/vof_solver.md (the
// frequency error falls about 4.5x per halving of h; 2 % still catches an inconsistent face
// density).

#include "ns_slosh_case.hpp"

namespace sloshkit::vof::test {
namespace {

TEST(NsSlosh, CylinderFirstModeAt16CellsPerRadius) {
  report(run_slosh(16, 3.0), "16 cells/R", 0.01, 0.05);
}

TEST(NsSlosh, CoarseCylinderFirstMode) {
  report(run_slosh(8, 2.0), "8 cells/R", 0.02, 0.08);
}

} // namespace
} // namespace sloshkit::vof::test
