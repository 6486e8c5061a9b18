// Fit times of the identification on 4 histories of 10^4 samples (docs/identify.md): the EMM fit
// (target under 5 s), SINDy and DMD fits of that size (target under 1 s each), Release. Prints the
// process CPU time of each fit call (std::clock, all threads; load on other cores does not inflate
// it) and the wall-clock time next to it. The histories are the synthetic ones of the EMM tests.
// Usage: identify_fit_bench (no arguments)
#include "synthetic_emm.hpp"

#include "sloshkit/identify/dmd.hpp"
#include "sloshkit/identify/emm_fit.hpp"
#include "sloshkit/identify/sindy.hpp"

#include <chrono>
#include <ctime>
#include <exception>
#include <iostream>

namespace sloshkit::identify {
namespace {

std::vector<EmmHistory> four_histories() {
  const test::EmmTruth truth;
  const double dt = 0.01;
  const double record = 99.99; // 10^4 samples
  return {test::make_emm_history("a", {0.004, 10.0, 30.0}, truth, record, dt, 0.02, 1),
          test::make_emm_history("b", {0.003, 6.0, 25.0}, truth, record, dt, 0.02, 2),
          test::make_emm_history("c", {0.006, 5.0, 40.0}, truth, record, dt, 0.02, 3),
          test::make_emm_history("d", {0.002, 25.0, 35.0}, truth, record, dt, 0.02, 4)};
}

struct Stopwatch {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  double wall_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  }
  double cpu_seconds() const { return static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC; }
};

void emm_four_histories_of_ten_thousand_samples() {
  const std::vector<EmmHistory> histories = four_histories();
  const Stopwatch watch;
  const EmmFitResult fit = fit_emm(histories, {});
  const double seconds = watch.cpu_seconds();
  std::cout << "EMM fit, " << histories.size() << " x " << histories[0].time.size()
            << " samples: " << fit.ipopt_status << (fit.converged ? "" : " (not converged)")
            << " in " << fit.iterations << " iterations; CPU time " << seconds
            << " s, target 5 s (wall " << watch.wall_seconds() << " s)\n";
}

void sindy_four_histories_of_ten_thousand_samples() {
  // States (Gamma, Gamma'), inputs (Omega, Omega'), degree-2 library of 15 terms, 4 x 10^4 rows.
  std::vector<SindyHistory> data;
  for (const EmmHistory& h : four_histories()) {
    SindyHistory s;
    s.time = h.time;
    s.states.resize(h.time.size(), 2);
    s.states.col(0) = h.torque;
    s.states.col(1) = savitzky_golay(h.torque, 0.01, 10, 3, 1);
    s.inputs.resize(h.time.size(), 2);
    s.inputs << h.rate, h.rate_derivative;
    data.push_back(s);
  }
  SindyOptions options;
  options.state_names = {"g", "gd"};
  options.input_names = {"w", "wd"};
  options.derivative.method = DerivativeMethod::savitzky_golay;
  const Stopwatch watch;
  const SindyModel model = fit_sindy(data, options);
  const double seconds = watch.cpu_seconds();
  std::cout << model.equations();
  std::cout << "SINDy fit, 4 x 10^4 samples, 15 terms: CPU time " << seconds
            << " s, target 1 s (wall " << watch.wall_seconds() << " s)\n";
}

void dmd_of_ten_thousand_samples() {
  // The four torque histories as four channels, 25 delays: a 100 x 9975 snapshot matrix.
  const std::vector<EmmHistory> histories = four_histories();
  Eigen::MatrixXd data(10000, 4);
  for (int c = 0; c < 4; ++c) {
    data.col(c) = histories[static_cast<std::size_t>(c)].torque;
  }
  DmdOptions options;
  options.delays = 25;
  const Stopwatch watch;
  const DmdModel model = fit_dmd(data, 0.01, options);
  const double seconds = watch.cpu_seconds();
  std::cout << "DMD fit, 4 channels x 10^4 samples, 25 delays: rank " << model.rank << "; CPU time "
            << seconds << " s, target 1 s (wall " << watch.wall_seconds() << " s)\n";
}

} // namespace
} // namespace sloshkit::identify

int main() {
  try {
    sloshkit::identify::emm_four_histories_of_ten_thousand_samples();
    sloshkit::identify::sindy_four_histories_of_ten_thousand_samples();
    sloshkit::identify::dmd_of_ten_thousand_samples();
  } catch (const std::exception& error) {
    std::cerr << "identify_fit_bench: " << error.what() << "\n";
    return 3;
  }
  return 0;
}
