#pragma once
// The Ipopt application the identification fits share (private to identify): MUMPS, the Hessian
// the problem gives ("exact"), no banner, and no options file (an empty name: a stray
// ./ipopt.opt must not override these options); and Ipopt's return status as text.
#include <IpIpoptApplication.hpp>

#include <string>

namespace sloshkit::identify::detail {

struct IpoptSettings {
  double tolerance = 1e-10; // tol
  int max_iterations = 300; // max_iter
  int print_level = 0;
  bool adaptive_mu = false; // mu_strategy adaptive (else Ipopt's monotone default)
};

// Throws std::runtime_error naming `fit` when Ipopt does not initialise.
Ipopt::SmartPtr<Ipopt::IpoptApplication> ipopt_application(const IpoptSettings& settings,
                                                           const std::string& fit);

std::string ipopt_status_text(Ipopt::ApplicationReturnStatus status);

} // namespace sloshkit::identify::detail
