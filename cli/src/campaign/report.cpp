// The campaign report (report.hpp). Plots go through identify's SVG plotter.
#include "campaign/report.hpp"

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
  static const char* colours[] = {"#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};
  return colours[index % 5];
}

void write_score_rows(std::ostream& out, const std::vector<Prediction>& predictions) {
  for (const Prediction& p : predictions) {
    out << "| " << p.manoeuvre << " | " << p.signal << " | " << p.model << " | "
        << number_text(p.score.nrmse, 4) << " | " << number_text(100.0 * p.score.peak_error, 3)
        << " % | " << number_text(p.score.measured_frequency, 5) << " | "
        << number_text(p.score.predicted_frequency, 5) << " |\n";
  }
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
        "| manoeuvre | signal | model | NRMSE | peak error | f measured [Hz] | f model [Hz] |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const ModelResult& m : results.models) {
    write_score_rows(md, m.held_out);
  }
  const std::string best = recommended_model(results.models);
  md << "\n**Recommended model:** "
     << (best.empty() ? std::string("none (every model failed)")
                      : "`" + best + "` (smallest worst-case held-out NRMSE), model file `" +
                            model_file_name(best) + "`")
     << ".\n\n";
  for (const ModelResult& m : results.models) {
    md << "## Model: " << m.model << "\n\n";
    for (const std::string& failure : m.failures) {
      md << "**Failed:** " << failure << "; no model file written.\n\n";
    }
    md << m.coefficients_markdown << "Fit on the training histories:\n\n"
       << "| manoeuvre | signal | model | NRMSE | peak error | f measured [Hz] | f model [Hz] |\n"
          "|---|---|---|---|---|---|---|\n";
    write_score_rows(md, m.training_fit);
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
        panel.series.push_back(report::series_of("measured", p.time, p.measured, "#1f77b4"));
      }
      panel.series.push_back(
          report::series_of(p.model + " (NRMSE " + number_text(p.score.nrmse, 3) + ")", p.time,
                            p.predicted, model_colour(m), true));
    }
  }
  std::vector<report::LinePlot> list;
  for (auto& [signal, panel] : panels) {
    list.push_back(std::move(panel));
  }
  return list;
}

} // namespace

std::string recommended_model(const std::vector<ModelResult>& models) {
  std::string best;
  double best_nrmse = std::numeric_limits<double>::infinity();
  for (const ModelResult& m : models) {
    if (m.failures.empty() && !m.held_out.empty() && worst_held_out_nrmse(m) < best_nrmse) {
      best_nrmse = worst_held_out_nrmse(m);
      best = m.model;
    }
  }
  return best;
}

void write_scores_csv(std::ostream& out, const std::vector<ModelResult>& models) {
  out << "model,manoeuvre,role,signal,nrmse,peak_error,measured_frequency_hz,"
         "predicted_frequency_hz,frequency_error\n"
      << std::setprecision(10);
  for (const ModelResult& m : models) {
    for (const auto* set : {&m.training_fit, &m.held_out}) {
      for (const Prediction& p : *set) {
        out << m.model << "," << p.manoeuvre << ","
            << (set == &m.held_out ? "held_out" : "training") << "," << p.signal << ","
            << p.score.nrmse << "," << p.score.peak_error << "," << p.score.measured_frequency
            << "," << p.score.predicted_frequency << "," << p.score.frequency_error << "\n";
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
