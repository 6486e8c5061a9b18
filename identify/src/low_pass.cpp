// The 2nd-order Butterworth section by the bilinear transform with the cut-off prewarped,
// K = tan(pi f_c dt) (Oppenheim & Schafer, Discrete-Time Signal Processing, sec. 7.1; the biquad
// coefficients of Bristow-Johnson's "Audio EQ Cookbook" with Q = 1/sqrt(2)), run forward and then
// backward over the reversed output (Gustafsson 1996, IEEE Trans. Signal Process. 44:988, for the
// end treatment: padding, and a start from the steady state of the first padded value, so no
// start-up transient enters the record).

#include "sloshkit/identify/low_pass.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sloshkit::identify {
namespace {

struct Biquad {
  double b0, b1, b2, a1, a2;
};

Biquad butterworth_section(double time_step, double cutoff_frequency) {
  constexpr double pi = 3.14159265358979323846;
  const double k = std::tan(pi * cutoff_frequency * time_step);
  const double inverse_q = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + k * inverse_q + k * k);
  const double b0 = k * k * norm;
  return {b0, 2.0 * b0, b0, 2.0 * (k * k - 1.0) * norm, (1.0 - k * inverse_q + k * k) * norm};
}

// One pass, starting from the steady state of x(0) (the section's gain at 0 Hz is 1).
Eigen::VectorXd filter_forward(const Biquad& s, const Eigen::VectorXd& x) {
  Eigen::VectorXd y(x.size());
  double x1 = x(0), x2 = x(0), y1 = x(0), y2 = x(0);
  for (Eigen::Index n = 0; n < x.size(); ++n) {
    y(n) = s.b0 * x(n) + s.b1 * x1 + s.b2 * x2 - s.a1 * y1 - s.a2 * y2;
    x2 = x1;
    x1 = x(n);
    y2 = y1;
    y1 = y(n);
  }
  return y;
}

} // namespace

Eigen::VectorXd zero_phase_low_pass(const Eigen::VectorXd& samples, double time_step,
                                    double cutoff_frequency) {
  const Eigen::Index n = samples.size();
  if (n < 4) {
    throw std::invalid_argument("low-pass filter: at least 4 samples are needed, got " +
                                std::to_string(n));
  }
  if (!samples.allFinite()) {
    throw std::invalid_argument("low-pass filter: the samples hold NaN or infinity");
  }
  if (!(time_step > 0.0) || !std::isfinite(time_step)) {
    throw std::invalid_argument("low-pass filter: the time step must be > 0 s, got " +
                                std::to_string(time_step));
  }
  const double nyquist = 0.5 / time_step;
  if (!(cutoff_frequency > 0.0 && cutoff_frequency < nyquist)) {
    throw std::invalid_argument("low-pass filter: the cut-off must lie in (0, " +
                                std::to_string(nyquist) + ") Hz (the Nyquist frequency), got " +
                                std::to_string(cutoff_frequency));
  }
  const Biquad section = butterworth_section(time_step, cutoff_frequency);
  // Odd reflection about each end over three periods of the cut-off: the padded signal continues
  // the record's value and slope, so the passes start and end without a jump.
  const Eigen::Index pad = std::min<Eigen::Index>(
      n - 1, static_cast<Eigen::Index>(std::ceil(3.0 / (cutoff_frequency * time_step))));
  Eigen::VectorXd padded(n + 2 * pad);
  for (Eigen::Index i = 0; i < pad; ++i) {
    padded(i) = 2.0 * samples(0) - samples(pad - i);
    padded(n + pad + i) = 2.0 * samples(n - 1) - samples(n - 2 - i);
  }
  padded.segment(pad, n) = samples;
  const Eigen::VectorXd forward = filter_forward(section, padded);
  const Eigen::VectorXd backward = filter_forward(section, forward.reverse());
  return backward.reverse().segment(pad, n);
}

} // namespace sloshkit::identify
