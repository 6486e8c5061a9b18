// The nonlinear EMM's model file (TOML), read by `slosh run`'s nonlinear EMM plant:
//   model = "nonlinear_emm"
//   total_mass = ...                       # kg, M of the fit (a_O = F_s / M)
//   slosh_mass = ...                       # kg
//   natural_frequency = [w_x, w_y, w_z]    # rad/s, body axes
//   damping_ratio = [zeta_x, zeta_y, zeta_z]
//   rest_position = [x, y, z]              # m from O
//   non_rotating_inertia = [D_x, D_y, D_z] # kg m^2
// Standard errors and the fit quality are written as comments for the reader.
#include "sloshkit/identify/nonlinear_emm.hpp"

#include <iomanip>
#include <ostream>
#include <sstream>

namespace sloshkit::identify {

void write_nonlinear_emm_model_file(std::ostream& out, const NonlinearEmmFit& fit,
                                    double total_mass) {
  const Eigen::VectorXd p = fit.parameters.to_vector();
  const Eigen::VectorXd& e = fit.standard_errors;
  const auto triple = [&](int first) {
    std::ostringstream text;
    text << std::setprecision(17) << "[" << p(first) << ", " << p(first + 1) << ", " << p(first + 2)
         << "]   # standard errors " << std::setprecision(3) << e(first) << ", " << e(first + 1)
         << ", " << e(first + 2);
    return text.str();
  };
  out << std::setprecision(17)
      << "model = \"nonlinear_emm\"   # a slosh mass on springs in the rotating body frame "
         "(docs/identify.md)\n"
      << "total_mass = " << total_mass << "   # kg, spacecraft with its liquid\n"
      << "slosh_mass = " << p(0) << "   # kg, standard error " << std::setprecision(3) << e(0)
      << "\n"
      << "natural_frequency = " << triple(1) << " (rad/s)\n"
      << "damping_ratio = " << triple(4) << "\n"
      << "rest_position = " << triple(7) << " (m)\n"
      << "non_rotating_inertia = " << triple(10) << " (kg m^2)\n"
      << std::setprecision(6) << "# Ipopt: " << fit.ipopt_status << ", " << fit.iterations
      << " iterations; residual standard deviation " << fit.residual_std(0) << ", "
      << fit.residual_std(1) << ", " << fit.residual_std(2) << " N m (x, y, z)\n";
}

} // namespace sloshkit::identify
