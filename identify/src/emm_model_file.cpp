// The EMM model file (TOML) that the coupling's EMM plant reads. The four-coefficient format:
//   model = "four_coefficient"
//   [x]
//   A_s = ...   B_s = ...   C_s = ...   K_s = ...
// one table per axis that has slosh. The spring-mass model writes model = "spring_mass" with
// slosh_mass [kg], natural_frequency [rad/s], damping_ratio [-] and lever_arm [m] per axis; the
// two-mode model model = "two_mode_spring_mass" with slosh_mass_2, natural_frequency_2 and
// damping_ratio_2 besides (no plant of `slosh run` reads it).
// Standard errors, frequency, damping and the fit quality are written as comments for the reader.
#include "sloshkit/identify/emm_fit.hpp"

#include <iomanip>
#include <ostream>
#include <stdexcept>

namespace sloshkit::identify {

void write_emm_model_file(std::ostream& out, const std::vector<EmmAxisModel>& axes) {
  if (axes.empty()) {
    throw std::invalid_argument("EMM model file: no axis to write");
  }
  const EmmKind kind = axes.front().fit.kind;
  for (const EmmAxisModel& axis : axes) {
    if (axis.axis != "x" && axis.axis != "y" && axis.axis != "z") {
      throw std::invalid_argument("EMM model file: axis must be x, y or z, got '" + axis.axis +
                                  "'");
    }
    if (axis.fit.kind != kind) {
      throw std::invalid_argument("EMM model file: all axes must use the same model");
    }
  }
  out << std::setprecision(17);
  if (kind == EmmKind::four_coefficient) {
    out << "model = \"four_coefficient\"   # per axis: Gamma_s'' = -A_s Omega - B_s Omega' - C_s "
           "Gamma_s' - K_s Gamma_s (SI)\n";
  } else if (kind == EmmKind::spring_mass) {
    out << "model = \"spring_mass\"   # per axis: z'' = -w^2 z - 2 zeta w z' - m L^2 Omega', "
           "Gamma_s = -(z'') (SI)\n";
  } else {
    out << "model = \"two_mode_spring_mass\"   # per axis and mode i: z_i'' = -w_i^2 z_i - 2 "
           "zeta_i w_i z_i' - m_i L^2 Omega', Gamma_s = -(z_1'' + z_2'') (SI)\n";
  }
  for (const EmmAxisModel& axis : axes) {
    const EmmFitResult& fit = axis.fit;
    out << "\n[" << axis.axis << "]\n";
    if (kind == EmmKind::four_coefficient) {
      for (Eigen::Index a = 0; a < fit.parameters.size(); ++a) {
        out << fit.parameter_names[static_cast<std::size_t>(a)] << " = " << fit.parameters(a)
            << "   # standard error " << std::setprecision(3) << fit.standard_errors(a)
            << std::setprecision(17) << "\n";
      }
    } else {
      out << "slosh_mass = " << fit.slosh_mass << "   # kg\n";
      out << "natural_frequency = " << fit.natural_frequency << "   # rad/s\n";
      out << "damping_ratio = " << fit.damping_ratio << "\n";
      if (kind == EmmKind::two_mode_spring_mass) {
        out << "slosh_mass_2 = " << fit.second_mode.slosh_mass << "   # kg\n";
        out << "natural_frequency_2 = " << fit.second_mode.natural_frequency << "   # rad/s\n";
        out << "damping_ratio_2 = " << fit.second_mode.damping_ratio << "\n";
      }
      out << "lever_arm = " << fit.lever_arm << "   # m\n";
    }
    out << std::setprecision(6) << "# natural frequency " << fit.natural_frequency << " rad/s ("
        << fit.natural_frequency / (2.0 * M_PI) << " Hz), damping ratio " << fit.damping_ratio
        << "; Ipopt: " << fit.ipopt_status << "\n";
    for (std::size_t h = 0; h < fit.nrmse.size(); ++h) {
      out << "# fit NRMSE on '" << fit.history_names[h] << "': " << fit.nrmse[h] << "\n";
    }
    out << std::setprecision(17);
  }
}

} // namespace sloshkit::identify
