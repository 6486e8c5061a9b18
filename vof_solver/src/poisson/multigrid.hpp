#pragma once
// Geometric multigrid V-cycle used as the preconditioner of conjugate gradients (multigrid.cpp).

#include "multigrid_level.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

namespace sloshkit::vof::detail {

/// The V-cycle in precision Scalar (float or double) for an operator held in double.
template <class Scalar> class Multigrid {
 public:
  /// Builds the coarse levels below `finest` (its active flags only): 2x2x2 aggregation until a
  /// level has at most `coarsest_max_unknowns` unknowns or cannot be coarsened further.
  Multigrid(const MultigridLevel<double>& finest, int coarsest_max_unknowns, int smoothing_sweeps,
            double coarse_correction_scale);

  /// Recomputes every coarse conductance from the finest level and refactorises the coarsest level.
  void update(const MultigridLevel<double>& finest);

  /// z = B r, one symmetric V-cycle with zero initial guess (B is SPD, so CG stays valid). A
  /// collective call: every thread of `team` calls it, and z is complete for all of them on return.
  void precondition(const std::vector<double>& r, std::vector<double>& z, const Team& team);

  int level_count() const { return static_cast<int>(levels_.size()); }

 private:
  void cycle(std::size_t level, const Team& team);
  void solve_coarsest(const std::vector<Scalar>& b, std::vector<Scalar>& x) const;

  std::vector<MultigridLevel<Scalar>> levels_;      ///< levels_[0] is the finest (converted copy)
  std::vector<std::vector<Scalar>> rhs_, solution_; ///< per level
  int smoothing_sweeps_;
  double coarse_correction_scale_;
  // Coarsest level: dense Cholesky of A with one cell per connected region grounded (removed),
  // applied between projections onto zero mean per region (multigrid.cpp).
  std::vector<std::size_t> coarsest_cells_;  ///< padded index of each kept unknown
  std::vector<std::size_t> coarsest_active_; ///< padded index of every unknown of the level
  std::vector<int> coarsest_region_;         ///< region of each entry of coarsest_active_
  std::vector<double> coarsest_region_size_; ///< unknowns per region
  mutable std::vector<double> coarsest_region_sum_;
  mutable std::vector<double> coarsest_work_; ///< padded, double
  Eigen::LLT<Eigen::MatrixXd> coarsest_factor_;
  mutable Eigen::VectorXd coarsest_vector_;
};

extern template class Multigrid<float>;
extern template class Multigrid<double>;

} // namespace sloshkit::vof::detail
