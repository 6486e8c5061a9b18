// The campaign report (report.hpp). Plots go through identify's SVG plotter.
#include "campaign/report.hpp"

#include "campaign/coupled_run.hpp"
#include "campaign/number_text.hpp"
#include "report/svg_plot.hpp"
#include "sloshkit/cli/output_files.hpp"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

namespace sloshkit::cli::campaign {
namespace fs = std::filesystem;

namespace {

const char* role_name(Role role) {
  return role == Role::training ? "training" : "held_out";
}

double worst_held_out_nrmse(const ModelResult& model) {
  double worst = 0.0;
  for (const Prediction& p : model.held_out) {
    worst = std::max(worst, p.score.nrmse);
  }
  return worst;
}

// One colour per model in plan order; measured data always blue and solid.
const char* model_colour(std::size_t index) {
  // The Tableau 10 palette without the measured history's blue: one colour per model of the
  // eight a plan can name, so no two curves of a panel share one.
  static const char* colours[] = {"#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                                  "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return colours[index % 9];
}

const CoupledRun* coupled_run_of(const std::vector<CoupledRun>& runs,
                                 const std::string& manoeuvre) {
  for (const CoupledRun& run : runs) {
    if (run.manoeuvre == manoeuvre) {
      return &run;
    }
  }
  return nullptr;
}

std::string coupled_status(const CoupledRun& run) {
  return run.bounded
             ? "bounded"
             : "**unstable**: diverges at t = " + number_text(run.divergence_time, 5) + " s";
}

// `coupled`: the model's coupled runs for a held-out table (a column "in the loop"); null for the
// training table.
void write_score_rows(std::ostream& out, const std::vector<Prediction>& predictions,
                      const std::vector<CoupledRun>* coupled) {
  for (const Prediction& p : predictions) {
    out << "| " << p.manoeuvre << " | " << p.signal << " | " << p.model << " | "
        << number_text(p.score.nrmse, 4) << " | " << number_text(100.0 * p.score.peak_error, 3)
        << " % | " << number_text(p.score.measured_frequency, 5) << " | "
        << number_text(p.score.predicted_frequency, 5) << " |";
    if (coupled != nullptr) {
      const CoupledRun* run = coupled_run_of(*coupled, p.manoeuvre);
      out << " " << (run != nullptr ? coupled_status(*run) : std::string("not run")) << " |";
    }
    out << "\n";
  }
}

void write_coupled_row(std::ostream& out, const std::string& model, const CoupledRun& run) {
  out << "| " << run.manoeuvre << " | " << model << " | " << coupled_status(run);
  if (!run.bounded) {
    out << " (" << run.divergence << ")";
  }
  out << " | ";
  for (std::size_t a = 0; a < run.axes.size(); ++a) {
    out << (a > 0 ? ", " : "") << run.axes[a] << " " << number_text(run.rate_nrmse[a], 4);
  }
  out << (run.bounded ? "" : " (up to the divergence)") << " |\n";
}

std::string recommendation_text(const std::vector<ModelResult>& models) {
  const Recommendation r = recommend(models);
  std::ostringstream text;
  text << "**Recommended model:** ";
  if (!r.model.empty()) {
    text << "`" << r.model << "` (smallest worst-case held-out NRMSE, "
         << number_text(r.worst_nrmse, 4)
         << ", among the models that fitted with a slosh mass the tank holds and stay bounded "
            "in the coupled run), model file `"
         << model_file_name(r.model) << "`.";
  } else if (!r.least_bad.empty()) {
    text << "none. No model reproduces the held-out CFD loads: the least bad, `" << r.least_bad
         << "`, has a worst-case held-out NRMSE of " << number_text(r.worst_nrmse, 4)
         << " (>= " << number_text(kNoSkillNrmse, 2)
         << ": no better than predicting zero torque on that manoeuvre).";
  } else {
    text << "none (every model failed, needs more slosh mass than the tank holds or is unstable "
            "in the coupled run).";
  }
  text << "\n\n";
  for (const ModelResult& m : models) {
    if (m.slosh_mass_on_bound) {
      text << "`" << m.model
           << "` is not recommended: its slosh mass ends on the liquid's mass (see its notes).\n\n";
    }
    for (const CoupledRun& run : m.coupled) {
      if (!run.bounded) {
        text << "`" << m.model << "` is not recommended: unstable in the loop (its coupled run of '"
             << run.manoeuvre << "' diverges at t = " << number_text(run.divergence_time, 5)
             << " s).\n\n";
        break;
      }
    }
  }
  return text.str();
}

std::string report_markdown(const Plan& plan, const CampaignResults& results) {
  std::ostringstream md;
  md << "# Identification campaign: " << plan.file.filename().string() << "\n\n"
     << "Base case `" << plan.base.filename().string() << "`, " << results.cases.size()
     << " manoeuvres (bang-stop-bang slews), cases in `" << plan.cases_directory.string()
     << "`.\n\n| manoeuvre | role | axes | torque [N m] | t_dur [s] | t_dwell [s] | run wall "
        "time [s] |\n|---|---|---|---|---|---|---|\n";
  for (const CaseRun& c : results.cases) {
    md << "| " << c.manoeuvre.name << " | " << role_name(c.manoeuvre.role) << " | "
       << c.manoeuvre.axes << " | " << c.manoeuvre.torque << " | " << c.manoeuvre.t_dur << " | "
       << c.manoeuvre.t_dwell << " | " << number_text(c.wall_seconds, 4) << " |\n";
  }
  md << "\nThis invocation: batch " << number_text(results.batch_wall_seconds, 4)
     << " s (cases already complete are skipped), fits and scores "
     << number_text(results.fit_wall_seconds, 4) << " s.\n\n";

  md << "## Scores on the held-out manoeuvres\n\nEvery model is simulated from rest with the "
        "measured body rate and its derivative; NRMSE = RMS(model - measured) / RMS(measured); "
        "peak error = (max|model| - max|measured|) / max|measured|; frequency = the dominant "
        "periodogram peak above 10 / record length. A prediction of zero scores NRMSE 1 and "
        "peak error -100 %, so a model whose scores are near those has no skill there.\n\n"
        "The last column is the model's coupled run (below).\n\n"
        "| manoeuvre | signal | model | NRMSE | peak error | f measured [Hz] | f model [Hz] | in "
        "the loop |\n|---|---|---|---|---|---|---|---|\n";
  for (const ModelResult& m : results.models) {
    write_score_rows(md, m.held_out, &m.coupled);
  }
  md << "\n## Coupled runs on the held-out manoeuvres\n\nEvery model in place of the CFD plant, "
        "its torque fed back: the body rate integrated from the history's initial rate by "
        "I_sat Omega' + Omega x (I_sat Omega + h_w) = Gamma_rw + Gamma_s + Gamma_d (trapezoidal "
        "rule per sample, implicit), with the history's wheel torque Gamma_rw and momentum h_w "
        "and the model's Gamma_s of the simulated rate. A run diverges when |Omega| exceeds "
     << number_text(kRateBoundFactor, 2)
     << " x the measured peak or a step has no finite solution; a model that diverges on any "
        "manoeuvre is unstable in the loop and not recommended. Rate NRMSE = RMS(Omega - "
        "Omega measured) / RMS(Omega measured) per excited axis; the rigid body alone (Gamma_s = "
        "0) is the reference a slosh model has to improve on.\n\n"
        "| manoeuvre | model | coupled run | rate NRMSE |\n|---|---|---|---|\n";
  for (const CoupledRun& run : results.rigid_body) {
    write_coupled_row(md, "rigid body alone", run);
  }
  for (const ModelResult& m : results.models) {
    for (const CoupledRun& run : m.coupled) {
      write_coupled_row(md, m.model, run);
    }
  }
  md << "\n" << recommendation_text(results.models);
  for (const ModelResult& m : results.models) {
    md << "## Model: " << m.model << "\n\n";
    for (const std::string& failure : m.failures) {
      md << "**Failed:** " << failure << "; no model file written.\n\n";
    }
    for (const std::string& note : m.notes) {
      md << "**On the bound:** " << note << ".\n\n";
    }
    md << m.coefficients_markdown << "Fit on the training histories:\n\n"
       << "| manoeuvre | signal | model | NRMSE | peak error | f measured [Hz] | f model [Hz] |\n"
          "|---|---|---|---|---|---|---|\n";
    write_score_rows(md, m.training_fit, nullptr);
    md << "\n";
  }
  md << "## Plots\n\n";
  for (const CaseRun& c : results.cases) {
    if (c.manoeuvre.role == Role::held_out) {
      md << "![" << c.manoeuvre.name << "](held_out-" << c.manoeuvre.name << ".svg)\n\n";
    }
  }
  return md.str();
}

std::vector<report::LinePlot> held_out_panels(const Manoeuvre& manoeuvre,
                                              const std::vector<ModelResult>& models) {
  std::map<std::string, report::LinePlot> panels; // by signal
  for (std::size_t m = 0; m < models.size(); ++m) {
    for (const Prediction& p : models[m].held_out) {
      if (p.manoeuvre != manoeuvre.name) {
        continue;
      }
      report::LinePlot& panel = panels[p.signal];
      if (panel.series.empty()) {
        panel.options.title = manoeuvre.name + " (held out): " + p.signal;
        panel.options.x_label = "time [s]";
        panel.options.y_label = p.signal + " [" + p.unit + "]";
        panel.options.y_range_series = 1; // the measured history sets the scale
        panel.series.push_back(report::series_of("measured", p.time, p.measured, "#1f77b4"));
      }
      panel.series.push_back(
          report::series_of(p.model + " (NRMSE " + number_text(p.score.nrmse, 3) +
                                (models[m].failures.empty() ? ")" : ", failed fit)"),
                            p.time, p.predicted, model_colour(m), true));
    }
  }
  std::vector<report::LinePlot> list;
  for (auto& [signal, panel] : panels) {
    list.push_back(std::move(panel));
  }
  return list;
}

} // namespace

Recommendation recommend(const std::vector<ModelResult>& models) {
  Recommendation r;
  std::string best;
  double best_nrmse = std::numeric_limits<double>::infinity();
  for (const ModelResult& m : models) {
    if (m.failures.empty() && !m.held_out.empty() && !unstable_in_loop(m) &&
        !m.slosh_mass_on_bound && worst_held_out_nrmse(m) < best_nrmse) {
      best_nrmse = worst_held_out_nrmse(m);
      best = m.model;
    }
  }
  if (best.empty()) {
    return r;
  }
  r.worst_nrmse = best_nrmse;
  (best_nrmse < kNoSkillNrmse ? r.model : r.least_bad) = best;
  return r;
}

std::string recommended_model(const std::vector<ModelResult>& models) {
  return recommend(models).model;
}

void write_scores_csv(std::ostream& out, const std::vector<ModelResult>& models) {
  out << "model,manoeuvre,role,signal,nrmse,peak_error,measured_frequency_hz,"
         "predicted_frequency_hz,frequency_error,coupled_bounded,coupled_divergence_time,"
         "coupled_rate_nrmse\n"
      << std::setprecision(10);
  for (const ModelResult& m : models) {
    for (const auto* set : {&m.training_fit, &m.held_out}) {
      for (const Prediction& p : *set) {
        out << m.model << "," << p.manoeuvre << ","
            << (set == &m.held_out ? "held_out" : "training") << "," << p.signal << ","
            << p.score.nrmse << "," << p.score.peak_error << "," << p.score.measured_frequency
            << "," << p.score.predicted_frequency << "," << p.score.frequency_error << ",";
        // The coupled run of a held-out manoeuvre: bounded, divergence time, and the rate NRMSE
        // of the signal's axis; empty for a training history.
        const CoupledRun* run =
            set == &m.held_out ? coupled_run_of(m.coupled, p.manoeuvre) : nullptr;
        if (run != nullptr) {
          const std::string axis = p.signal.substr(p.signal.size() - 1);
          const auto a = std::find(run->axes.begin(), run->axes.end(), axis) - run->axes.begin();
          out << (run->bounded ? "true" : "false") << ","
              << (run->bounded ? std::string() : number_text(run->divergence_time, 10)) << ","
              << run->rate_nrmse[static_cast<std::size_t>(a)];
        } else {
          out << ",,";
        }
        out << "\n";
      }
    }
  }
}

std::vector<fs::path> write_report(const Plan& plan, const CampaignResults& results) {
  OutputFiles files(plan.report_directory);
  files.stage("report.md", [&](std::ostream& out) { out << report_markdown(plan, results); });
  files.stage("scores.csv", [&](std::ostream& out) { write_scores_csv(out, results.models); });
  for (const CaseRun& c : results.cases) {
    if (c.manoeuvre.role == Role::held_out) {
      files.stage("held_out-" + c.manoeuvre.name + ".svg", [&](std::ostream& out) {
        out << report::svg_stacked_plots(held_out_panels(c.manoeuvre, results.models));
      });
    }
  }
  for (const ModelResult& m : results.models) {
    if (!m.model_file_name.empty()) {
      files.stage(m.model_file_name, [&](std::ostream& out) { out << m.model_file_text; });
    }
  }
  files.commit();
  for (const ModelResult& m : results.models) {
    if (m.model_file_name.empty()) { // a model file of an earlier run must not outlive its fit
      std::error_code ignored;
      fs::remove(plan.report_directory / model_file_name(m.model), ignored);
    }
  }
  return files.paths();
}

} // namespace sloshkit::cli::campaign
