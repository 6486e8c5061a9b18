#pragma once
// The campaign's fitted models as SloshSteppers (coupled_run.hpp), each advanced by its own
// simulator so that the coupled run and the free-run score integrate the same equations:
//   EMMs         identify::continue_emm (simulate_emm's Hermite-Simpson pairs), per axis; an
//                axis without a fit has no slosh
//   narx         NarxModel::predict, neural_narx NeuralNarxModel::predict
//   dmdc         HankelDmdcModel::step
//   sindy        SindyModel::simulate over one sample step from the accepted state
//   nonlinear_emm  simulate_nonlinear_emm over one sample step from the accepted state
// The three-axis models take the campaign's inputs Omega x, y, z then Omega' x, y, z and give
// Gamma_s x, y, z as their first three outputs (model_scores.cpp).

#include "campaign/coupled_run.hpp"
#include "sloshkit/identify/emm_fit.hpp"
#include "sloshkit/identify/hankel_dmdc.hpp"
#include "sloshkit/identify/narx.hpp"
#include "sloshkit/identify/neural_narx.hpp"
#include "sloshkit/identify/nonlinear_emm.hpp"
#include "sloshkit/identify/sindy.hpp"

#include <memory>
#include <vector>

namespace sloshkit::cli::campaign {

/// `dt`: the sample step of the histories the stepper is run on, s.
std::unique_ptr<SloshStepper> emm_stepper(const std::vector<identify::EmmAxisModel>& axes,
                                          double dt);
std::unique_ptr<SloshStepper> narx_stepper(const identify::NarxModel& model);
std::unique_ptr<SloshStepper> neural_narx_stepper(const identify::NeuralNarxModel& model);
std::unique_ptr<SloshStepper> dmdc_stepper(const identify::HankelDmdcModel& model);
std::unique_ptr<SloshStepper> sindy_stepper(const identify::SindyModel& model, double dt);
std::unique_ptr<SloshStepper> nonlinear_emm_stepper(const identify::NonlinearEmmParameters& model,
                                                    double total_mass, double dt);

} // namespace sloshkit::cli::campaign
