// Amplitude spectrum, RMS split at a cut-off and dominant frequencies of a uniformly sampled
// history (the method is in spectrum.hpp). The FFT is Eigen's (kissfft backend, header-only).
#include "sloshkit/identify/spectrum.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sloshkit::identify {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The smallest M >= n whose only prime factors are 2, 3 and 5 (kissfft handles other factors with
// an O(M p) butterfly, slow for large primes p); such M are dense, so M / n stays below ~1.1 for
// histories of more than a few hundred samples.
Eigen::Index fast_fft_length(Eigen::Index n) {
  for (Eigen::Index m = n;; ++m) {
    Eigen::Index rest = m;
    for (const Eigen::Index p : {2, 3, 5}) {
      while (rest % p == 0) {
        rest /= p;
      }
    }
    if (rest == 1) {
      return m;
    }
  }
}

// A dominant frequency is a local maximum of the amplitude that is the largest within +-half_width
// bins (wider than the Hann main lobe, +-2 bins, and its first two side lobes at -31 and -41 dB)
// and at least 1 % of the largest amplitude (the third side lobe is at -47 dB).
bool is_dominant_peak(const Eigen::VectorXd& amplitude, Eigen::Index k, Eigen::Index half_width,
                      double floor) {
  if (!(amplitude(k) > 0.0) || amplitude(k) < floor) {
    return false;
  }
  const Eigen::Index last = amplitude.size() - 1;
  for (Eigen::Index j = std::max<Eigen::Index>(1, k - half_width);
       j <= std::min(last, k + half_width); ++j) {
    // Ties go to the lower bin, so a flat top yields one peak.
    if (amplitude(j) > amplitude(k) || (amplitude(j) == amplitude(k) && j < k)) {
      return false;
    }
  }
  return true;
}

// The peak's frequency refined by the vertex of the parabola through the log amplitudes of bin k
// and its neighbours (Gaussian interpolation; for the Hann window within ~0.05 bin).
SpectralPeak refined_peak(const AmplitudeSpectrum& s, Eigen::Index k) {
  SpectralPeak peak{s.frequency(k), s.amplitude(k)};
  if (k < 1 || k + 1 >= s.amplitude.size() || s.amplitude(k - 1) <= 0.0 ||
      s.amplitude(k + 1) <= 0.0) {
    return peak;
  }
  const double left = std::log(s.amplitude(k - 1));
  const double centre = std::log(s.amplitude(k));
  const double right = std::log(s.amplitude(k + 1));
  const double curvature = left - 2.0 * centre + right;
  if (curvature < 0.0) {
    const double offset = 0.5 * (left - right) / curvature;
    peak.frequency += std::clamp(offset, -0.5, 0.5) * (s.frequency(1) - s.frequency(0));
  }
  return peak;
}

std::string text(double value) {
  std::ostringstream s;
  s.precision(6);
  s << value;
  return s.str();
}

} // namespace

double AmplitudeSpectrum::noise_ratio() const {
  if (rms_below > 0.0) {
    return rms_above / rms_below;
  }
  return rms_above > 0.0 ? std::numeric_limits<double>::infinity()
                         : std::numeric_limits<double>::quiet_NaN();
}

AmplitudeSpectrum amplitude_spectrum(const Eigen::VectorXd& samples, double time_step,
                                     const SpectrumOptions& options) {
  const Eigen::Index n = samples.size();
  if (n < kMinimumSpectrumSamples) {
    throw std::invalid_argument("spectrum: " + std::to_string(n) + " samples; at least " +
                                std::to_string(kMinimumSpectrumSamples) +
                                " are needed to resolve a spectrum");
  }
  if (!(time_step > 0.0) || !std::isfinite(time_step)) {
    throw std::invalid_argument("spectrum: the time step must be positive, got " + text(time_step) +
                                " s");
  }
  if (!samples.allFinite()) {
    throw std::invalid_argument("spectrum: the samples hold NaN or infinite values");
  }
  AmplitudeSpectrum s;
  s.resolution = 1.0 / (static_cast<double>(n) * time_step);
  const double nyquist = 0.5 / time_step;
  if (!(options.cutoff_frequency > s.resolution && options.cutoff_frequency < nyquist)) {
    throw std::invalid_argument(
        "spectrum: cut-off " + text(options.cutoff_frequency) +
        " Hz must lie between the resolution 1/(N dt) = " + text(s.resolution) +
        " Hz and the Nyquist frequency " + text(nyquist) + " Hz of " + std::to_string(n) +
        " samples at dt = " + text(time_step) + " s");
  }

  const Eigen::Index m = fast_fft_length(n);
  Eigen::VectorXd window(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    window(i) = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(n)));
  }
  const double window_sum = window.sum();
  const double window_square_sum = window.squaredNorm();
  const double weighted_mean = window.dot(samples) / window_sum;
  std::vector<double> padded(static_cast<std::size_t>(m), 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    padded[static_cast<std::size_t>(i)] = window(i) * (samples(i) - weighted_mean);
  }
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<std::complex<double>> transform;
  fft.fwd(transform, padded);

  const Eigen::Index bins = m / 2 + 1;
  s.frequency.resize(bins);
  s.amplitude.resize(bins);
  double below = 0.0;
  double above = 0.0;
  for (Eigen::Index k = 0; k < bins; ++k) {
    // One-sided: every bin but 0 and (for even M) M/2 stands for itself and its mirror -k.
    const double sides = (k == 0 || 2 * k == m) ? 1.0 : 2.0;
    const double magnitude = std::abs(transform[static_cast<std::size_t>(k)]);
    s.frequency(k) = static_cast<double>(k) / (static_cast<double>(m) * time_step);
    s.amplitude(k) = sides * magnitude / window_sum;
    const double power =
        sides * magnitude * magnitude / (static_cast<double>(m) * window_square_sum);
    (s.frequency(k) < options.cutoff_frequency ? below : above) += power;
  }
  s.rms_below = std::sqrt(below);
  s.rms_above = std::sqrt(above);

  const Eigen::Index half_width =
      static_cast<Eigen::Index>(std::ceil(4.0 * static_cast<double>(m) / static_cast<double>(n)));
  const double floor = 1e-2 * s.amplitude.maxCoeff();
  std::vector<Eigen::Index> candidates;
  Eigen::Index above_cutoff = -1;
  for (Eigen::Index k = 1; k < bins; ++k) {
    if (is_dominant_peak(s.amplitude, k, half_width, floor)) {
      candidates.push_back(k);
    }
    if (s.frequency(k) >= options.cutoff_frequency &&
        (above_cutoff < 0 || s.amplitude(k) > s.amplitude(above_cutoff))) {
      above_cutoff = k;
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return s.amplitude(a) > s.amplitude(b); });
  const std::size_t count =
      std::min(candidates.size(), static_cast<std::size_t>(std::max(0, options.peak_count)));
  for (std::size_t i = 0; i < count; ++i) {
    s.peaks.push_back(refined_peak(s, candidates[i]));
  }
  if (above_cutoff > 0 && s.amplitude(above_cutoff) > 0.0) {
    s.peak_above_cutoff = refined_peak(s, above_cutoff);
  }
  return s;
}

double uniform_time_step(const Eigen::VectorXd& time, const std::string& source) {
  const Eigen::Index n = time.size();
  if (n < 2) {
    throw std::invalid_argument(source + ": " + std::to_string(n) +
                                " time samples; a spectrum needs a sampled history");
  }
  // Steps are compared with the median step, so the message names the step that differs.
  std::vector<double> steps(static_cast<std::size_t>(n - 1));
  for (Eigen::Index k = 1; k < n; ++k) {
    steps[static_cast<std::size_t>(k - 1)] = time(k) - time(k - 1);
  }
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double median_step = sorted[sorted.size() / 2];
  for (Eigen::Index k = 1; k < n; ++k) {
    const double step = steps[static_cast<std::size_t>(k - 1)];
    if (!(median_step > 0.0) || !(std::abs(step - median_step) <= 1e-6 * median_step)) {
      throw std::invalid_argument(
          source + ": the time steps are not uniform: the step from t = " + text(time(k - 1)) +
          " s to t = " + text(time(k)) + " s is " + text(step) + " s, the median step is " +
          text(median_step) + " s (the spectrum needs uniform samples; choose --from/--to inside " +
          "a uniformly sampled part)");
    }
  }
  return (time(n - 1) - time(0)) / static_cast<double>(n - 1);
}

std::vector<std::string> slosh_load_columns(const Dataset& history) {
  std::vector<std::string> columns;
  for (const std::string& name : history.names) {
    if (name.rfind("force_s_", 0) == 0 || name.rfind("gamma_s_", 0) == 0) {
      columns.push_back(name);
    }
  }
  return columns;
}

} // namespace sloshkit::identify
