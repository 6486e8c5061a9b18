// Zero-phase low-pass filter of a uniformly sampled signal: a 2nd-order Butterworth section run
// forward then backward (the method of MATLAB's and SciPy's filtfilt): the gain of the pair is the
// squared gain of the section, 1 / (1 + (f / f_c)^4), falling 24 dB per octave above f_c, and the
// phase is zero, so a peak keeps its time. Used to compare slosh-load histories in the band the
// reduced models and the grid study look at (below 2 Hz for the SPICEsat tank, whose slosh modes
// lie near 0.3 Hz).
#pragma once

#include <Eigen/Dense>

namespace sloshkit::identify {

// `samples` at step `time_step` [s] low-passed at `cutoff_frequency` [Hz] (the -6 dB point of the
// pair: each pass is a Butterworth section with -3 dB there). The ends are padded
// by odd reflection over three time constants of the section (at most the record) so the filter
// starts and ends on the signal's own trend. Throws std::invalid_argument for fewer than 4
// samples, a non-finite sample, a step that is not positive, or a cut-off that is not below the
// Nyquist frequency 1 / (2 time_step).
Eigen::VectorXd zero_phase_low_pass(const Eigen::VectorXd& samples, double time_step,
                                    double cutoff_frequency);

} // namespace sloshkit::identify
