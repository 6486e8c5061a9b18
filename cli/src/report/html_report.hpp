#pragma once
// Self-contained HTML reports (inline SVG, inline CSS, no external files) for a case and for a
// batch: histories of wheel torque, rates, F_s and Gamma_s; the pad pressure heat map when the case
// has out/pads.csv; an EMM-vs-CFD overlay of Gamma_s when out/emm_history.csv (or
// reference/history.csv) exists; for a CFD case with interface snapshots, pictures of the liquid
// (liquid_pictures.hpp); the paper's table (peak F_s, peak Gamma_s, peak pad pressure,
// Omega_s', Omega_s per excitation) beside reference values from reference.toml; the sizing table.

#include "report/liquid_pictures.hpp"

#include "sloshkit/sizing/sizing_checks.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sloshkit::cli::report {

struct CaseData {
  std::string name;
  std::filesystem::path case_dir;
  std::string excitation; ///< excitation.axes from case.toml, if given
  std::string status;     ///< from out/batch-status.json ("" if never batch-run)
  double wall_seconds = 0.0;
  std::optional<table::NumericTable> history;
  std::optional<table::NumericTable> pads;
  std::optional<table::NumericTable> overlay;
  std::string overlay_source;
  std::optional<sizing::SloshSignals> signals;
  std::optional<sizing::SizingReport> sizing;
  std::string pad_map; ///< SVG of the pads at the peak time (pad_map.hpp), empty if none
  std::optional<LiquidPictures> liquid;    ///< out/vtk/interface.pvd drawn, if the case has it
  std::optional<double> peak_pad_pressure; ///< Pa
  std::map<std::string, double>
      reference;                  ///< peak_force [N], peak_torque [N m], peak_pad_pressure_psi
  std::vector<std::string> notes; ///< what could not be read, shown on the page
};

/// Reads what the case has; a missing or unreadable file becomes an entry in `notes`.
CaseData load_case_data(const std::filesystem::path& case_dir, const sizing::SensorSuite& suite,
                        std::optional<double> summary_pad_peak);

std::string case_report_html(const CaseData& data);
/// `links[i]` = relative path from the batch page to case i's page.
std::string batch_report_html(const std::string& title, const std::vector<CaseData>& cases,
                              const std::vector<std::string>& links);

} // namespace sloshkit::cli::report
