// Load quality of a sampled history: its amplitude spectrum (Hann window, window-weighted mean
// removed), the RMS below and above a cut-off frequency, and the dominant frequencies.
//
// For samples x_n, n = 0..N-1, at step dt and the periodic Hann window w_n = (1 - cos(2 pi n /
// N))/2 (Harris 1978), y_n = w_n (x_n - m) with m = sum w x / sum w, so the windowed signal has no
// mean. Y_k is the DFT of y zero-padded to M >= N points (M has only the prime factors 2, 3, 5, so
// the FFT stays fast), f_k = k / (M dt). Parseval's theorem, sum y_n^2 = (1/M) sum_k |Y_k|^2,
// splits the window-weighted mean square sum y_n^2 / sum w_n^2 (the plain mean square for a
// stationary signal) over frequency; the bins below the cut-off give rms_below, the others
// rms_above. The single-sided amplitude 2 |Y_k| / sum w reads a sinusoid's amplitude at its peak
// (its bin's scalloping aside).
#pragma once

#include "sloshkit/identify/dataset.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace sloshkit::identify {

struct SpectrumOptions {
  double cutoff_frequency = 5.0; // Hz: bins with f < cutoff are "below"
  int peak_count = 5;            // how many dominant frequencies to list
};

struct SpectralPeak {
  double frequency = 0.0; // Hz, refined between bins by a parabola through the log amplitudes
  double amplitude = 0.0; // the bin's single-sided amplitude, unit of the signal
};

struct AmplitudeSpectrum {
  Eigen::VectorXd frequency; // Hz, f_k = k / (M dt), k = 0..M/2
  Eigen::VectorXd amplitude; // single-sided amplitude per bin, unit of the signal
  double resolution = 0.0;   // Hz, 1 / (N dt): the spacing of independent bins
  double rms_below = 0.0;    // RMS of the part below the cut-off (window-weighted, mean removed)
  double rms_above = 0.0;    // RMS of the part at and above the cut-off
  std::vector<SpectralPeak> peaks; // strongest first, at most peak_count
  SpectralPeak peak_above_cutoff;  // strongest peak at or above the cut-off (amplitude 0 if none)

  // rms_above / rms_below: infinite when only the part above the cut-off fluctuates, NaN for a
  // constant signal.
  double noise_ratio() const;
};

// The fewest samples accepted: the Hann main lobe is 4 bins wide, so shorter records have no
// resolvable structure.
constexpr Eigen::Index kMinimumSpectrumSamples = 16;

// The spectrum of uniformly sampled `samples` at step `time_step`. Throws std::invalid_argument for
// fewer than kMinimumSpectrumSamples samples, a non-finite value, a step that is not positive, or a
// cut-off that is not between the resolution and the Nyquist frequency.
AmplitudeSpectrum amplitude_spectrum(const Eigen::VectorXd& samples, double time_step,
                                     const SpectrumOptions& options);

// The step of `time`, which must be strictly increasing and uniform: every step within 1e-6 of the
// median step (histories write times with 17 digits, so a uniform clock deviates by ~1e-12). Throws
// std::invalid_argument naming `source` and the first step that differs.
double uniform_time_step(const Eigen::VectorXd& time, const std::string& source);

// The slosh load columns of a history (force_s_*, gamma_s_*), in file order.
std::vector<std::string> slosh_load_columns(const Dataset& history);

} // namespace sloshkit::identify
