// The shared Ipopt application and status text (ipopt_support.hpp).
#include "ipopt_support.hpp"

#include <stdexcept>

namespace sloshkit::identify::detail {

Ipopt::SmartPtr<Ipopt::IpoptApplication> ipopt_application(const IpoptSettings& settings,
                                                           const std::string& fit) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("linear_solver", "mumps");
  app->Options()->SetStringValue("hessian_approximation", "exact");
  if (settings.adaptive_mu) {
    app->Options()->SetStringValue("mu_strategy", "adaptive");
  }
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", settings.tolerance);
  app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
  app->Options()->SetIntegerValue("print_level", settings.print_level);
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error(fit + ": Ipopt failed to initialise");
  }
  return app;
}

std::string ipopt_status_text(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
  case Ipopt::Solve_Succeeded:
    return "Solve_Succeeded";
  case Ipopt::Solved_To_Acceptable_Level:
    return "Solved_To_Acceptable_Level";
  case Ipopt::Infeasible_Problem_Detected:
    return "Infeasible_Problem_Detected";
  case Ipopt::Search_Direction_Becomes_Too_Small:
    return "Search_Direction_Becomes_Too_Small";
  case Ipopt::Diverging_Iterates:
    return "Diverging_Iterates";
  case Ipopt::Maximum_Iterations_Exceeded:
    return "Maximum_Iterations_Exceeded";
  case Ipopt::Restoration_Failed:
    return "Restoration_Failed";
  case Ipopt::Error_In_Step_Computation:
    return "Error_In_Step_Computation";
  case Ipopt::Invalid_Number_Detected:
    return "Invalid_Number_Detected";
  default:
    return "Ipopt status " + std::to_string(static_cast<int>(status));
  }
}

} // namespace sloshkit::identify::detail
