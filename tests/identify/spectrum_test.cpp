// The load-quality spectrum (identify/spectrum.hpp) against signals whose answer is known:
// - sinusoids below and above the cut-off: the RMS split equals the sinusoids' RMS, sqrt(sum A^2/2)
//   per side, to 1e-3 relative. The remaining error is the Hann^2 weighting of each sin^2 and of
//   the cross products (their oscillations, tens of cycles per record, average out to ~1e-6) and
//   the window's leakage across the cut-off (sinusoids 100+ bins away, Hann side lobes fall as
//   1/bin^3);
// - the same record: the dominant frequencies are the sinusoids', within one bin 1/(N dt);
// - Parseval: rms_below^2 + rms_above^2 equals the window-weighted mean square summed directly in
//   time (an independent path to the FFT's normalisation), to round-off (1e-10);
// - a sinusoid on a bin centre: its amplitude is read exactly (coherent gain of the window, 1e-9);
// - bad input: too few samples, a cut-off outside (resolution, Nyquist), non-uniform steps.
#include "sloshkit/identify/spectrum.hpp"

#include "support/expect_relative.hpp"
#include "support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace sloshkit::identify {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Sinusoid {
  double amplitude;
  double frequency; // Hz
  double phase;
};

// 4001 samples at 0.01 s (40 s, a prime count: the FFT runs on the zero-padded 4050 points), a
// constant offset, two slosh-like components below 5 Hz and two "noise" components above it.
const Sinusoid kBelow[] = {{2e-4, 0.31, 0.3}, {5e-5, 1.37, 1.1}};
const Sinusoid kAbove[] = {{1e-5, 12.3, 0.7}, {4e-6, 31.7, 2.0}};
constexpr Eigen::Index kSamples = 4001;
constexpr double kStep = 0.01;

Eigen::VectorXd synthetic_load() {
  Eigen::VectorXd x = Eigen::VectorXd::Constant(kSamples, 3e-3);
  for (Eigen::Index n = 0; n < kSamples; ++n) {
    const double t = kStep * static_cast<double>(n);
    for (const Sinusoid& s : kBelow) {
      x(n) += s.amplitude * std::sin(2.0 * kPi * s.frequency * t + s.phase);
    }
    for (const Sinusoid& s : kAbove) {
      x(n) += s.amplitude * std::sin(2.0 * kPi * s.frequency * t + s.phase);
    }
  }
  return x;
}

double rms_of(const Sinusoid (&parts)[2]) {
  return std::sqrt(
      0.5 * (parts[0].amplitude * parts[0].amplitude + parts[1].amplitude * parts[1].amplitude));
}

TEST(Spectrum, SplitsTheRmsAtTheCutoff) {
  const AmplitudeSpectrum s = amplitude_spectrum(synthetic_load(), kStep, SpectrumOptions{});
  test_support::expect_relative("RMS below 5 Hz", s.rms_below, rms_of(kBelow), 1e-3);
  test_support::expect_relative("RMS above 5 Hz", s.rms_above, rms_of(kAbove), 1e-3);
  test_support::expect_relative("ratio above/below", s.noise_ratio(),
                                rms_of(kAbove) / rms_of(kBelow), 2e-3);
}

TEST(Spectrum, FindsTheDominantFrequenciesWithinOneBin) {
  SpectrumOptions options;
  options.peak_count = 4;
  const AmplitudeSpectrum s = amplitude_spectrum(synthetic_load(), kStep, options);
  const double bin = 1.0 / (kSamples * kStep);
  EXPECT_NEAR(s.resolution, bin, 1e-15);
  ASSERT_EQ(s.peaks.size(), 4U);
  const Sinusoid expected[] = {kBelow[0], kBelow[1], kAbove[0], kAbove[1]}; // by amplitude
  for (std::size_t i = 0; i < 4; ++i) {
    std::printf("peak %zu: measured %.5f Hz (amplitude %.4g), expected %.5f Hz (%.4g), error "
                "%.3f bin, tolerance 1 bin\n",
                i, s.peaks[i].frequency, s.peaks[i].amplitude, expected[i].frequency,
                expected[i].amplitude, (s.peaks[i].frequency - expected[i].frequency) / bin);
    EXPECT_NEAR(s.peaks[i].frequency, expected[i].frequency, bin);
    // The Hann window's scalloping loss is at most 1.42 dB (15.1 %) between bin centres.
    EXPECT_NEAR(s.peaks[i].amplitude, expected[i].amplitude, 0.152 * expected[i].amplitude);
  }
  EXPECT_NEAR(s.peak_above_cutoff.frequency, kAbove[0].frequency, bin);
}

TEST(Spectrum, ParsevalMatchesTheWindowedMeanSquareInTime) {
  const Eigen::VectorXd x = synthetic_load();
  const AmplitudeSpectrum s = amplitude_spectrum(x, kStep, SpectrumOptions{});
  // Direct sums: the periodic Hann window, its weighted mean, the weighted mean square.
  double w_sum = 0.0;
  double wx_sum = 0.0;
  for (Eigen::Index n = 0; n < kSamples; ++n) {
    const double w = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(n) / kSamples));
    w_sum += w;
    wx_sum += w * x(n);
  }
  const double mean = wx_sum / w_sum;
  double wy2_sum = 0.0;
  double w2_sum = 0.0;
  for (Eigen::Index n = 0; n < kSamples; ++n) {
    const double w = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(n) / kSamples));
    wy2_sum += w * w * (x(n) - mean) * (x(n) - mean);
    w2_sum += w * w;
  }
  test_support::expect_relative("spectral mean square",
                                s.rms_below * s.rms_below + s.rms_above * s.rms_above,
                                wy2_sum / w2_sum, 1e-10);
}

TEST(Spectrum, ReadsTheAmplitudeOfABinCentredSinusoid) {
  // 1000 samples (= 2^3 5^3, no padding), 4.7 Hz = bin 47 at dt = 0.01 s.
  const Eigen::Index n = 1000;
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i) = 0.25 * std::cos(2.0 * kPi * 4.7 * kStep * static_cast<double>(i) + 0.4);
  }
  const AmplitudeSpectrum s = amplitude_spectrum(x, kStep, SpectrumOptions{});
  EXPECT_NEAR(s.frequency(47), 4.7, 1e-12);
  test_support::expect_relative("bin-centred amplitude", s.amplitude(47), 0.25, 1e-9);
  test_support::expect_relative("bin-centred RMS", s.rms_below, 0.25 / std::sqrt(2.0), 1e-9);
  ASSERT_FALSE(s.peaks.empty());
  EXPECT_NEAR(s.peaks.front().frequency, 4.7, 1e-9);
  EXPECT_EQ(s.peaks.size(), 1U); // the side lobes are not peaks
  EXPECT_EQ(s.peak_above_cutoff.amplitude < 1e-12, true);
}

TEST(Spectrum, RejectsTooFewSamplesAndACutoffOutOfRange) {
  const std::string few = test_support::thrown_message<std::invalid_argument>(
      [] { amplitude_spectrum(Eigen::VectorXd::Ones(15), kStep, SpectrumOptions{}); });
  EXPECT_NE(few.find("15 samples; at least 16"), std::string::npos) << few;
  SpectrumOptions above_nyquist;
  above_nyquist.cutoff_frequency = 60.0;
  const std::string nyquist = test_support::thrown_message<std::invalid_argument>(
      [&] { amplitude_spectrum(synthetic_load(), kStep, above_nyquist); });
  EXPECT_NE(nyquist.find("Nyquist frequency 50 Hz"), std::string::npos) << nyquist;
  SpectrumOptions below_resolution;
  below_resolution.cutoff_frequency = 0.01;
  EXPECT_THROW(amplitude_spectrum(synthetic_load(), kStep, below_resolution),
               std::invalid_argument);
}

TEST(Spectrum, RequiresUniformTimeSteps) {
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(101, 0.0, 1.0);
  EXPECT_NEAR(uniform_time_step(t, "h.csv"), 0.01, 1e-15);
  t(100) = 0.995; // a shortened last step
  const std::string message =
      test_support::thrown_message<std::invalid_argument>([&] { uniform_time_step(t, "h.csv"); });
  EXPECT_NE(message.find("h.csv: the time steps are not uniform: the step from t = 0.99 s to "
                         "t = 0.995 s"),
            std::string::npos)
      << message;
}

TEST(Spectrum, AConstantSignalHasNoPeaksAndNoRatio) {
  const AmplitudeSpectrum s =
      amplitude_spectrum(Eigen::VectorXd::Constant(100, 2.5), kStep, SpectrumOptions{});
  EXPECT_EQ(s.rms_below, 0.0);
  EXPECT_EQ(s.rms_above, 0.0);
  EXPECT_TRUE(std::isnan(s.noise_ratio()));
  EXPECT_TRUE(s.peaks.empty());
  EXPECT_EQ(s.peak_above_cutoff.amplitude, 0.0);
}

TEST(Spectrum, DefaultColumnsAreTheSloshLoads) {
  Dataset h;
  h.names = {"time", "force_x", "moment_y", "force_s_x", "force_s_y", "gamma_s_z", "omega_x"};
  EXPECT_EQ(slosh_load_columns(h),
            (std::vector<std::string>{"force_s_x", "force_s_y", "gamma_s_z"}));
}

} // namespace
} // namespace sloshkit::identify
