// The NARX model file `slosh campaign` writes (narx_model.csv) and the NARX plant of `slosh run`
// reads: a comment line with the structure,
//   # polynomial NARX: ...; output lags 2, input lags 1, input degree 2, sample step 0.01 s
// a header `regressor,<output>,...`, then one row per regressor (narx.hpp's names and order) with
// its coefficient for each output, 17 significant digits so the file holds the model exactly.
#pragma once

#include "sloshkit/identify/narx.hpp"

#include <istream>
#include <ostream>

namespace sloshkit::identify {

struct NarxModelFile {
  NarxModel model;
  double sample_step = 0.0; ///< s, the step of the histories the model was fitted on
};

void write_narx_model_file(std::ostream& out, const NarxModelFile& file);

// Throws std::invalid_argument naming the line and what is wrong: a missing or malformed
// structure line, a header without outputs, a regressor other than the structure implies (the
// input names are those of the plain regressors at lag 0), a non-finite coefficient.
NarxModelFile read_narx_model_file(std::istream& in);

} // namespace sloshkit::identify
