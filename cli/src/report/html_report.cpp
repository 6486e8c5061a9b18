// HTML report pages (see html_report.hpp). The paper's table (Fogel et al., SPICEsat paper, CFD
// results table): per excitation the peaks over time of |F_s| (N), |Gamma_s| (N m), pad pressure
// (psi), |Omega_s'| = |I_sat^-1 Gamma_s| (rad/s^2) and |Omega_s| (rad/s).
#include "report/html_report.hpp"

#include "report/pad_map.hpp"

#include "report/svg_plot.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

namespace sloshkit::cli::report {
namespace fs = std::filesystem;

namespace {

std::string number(double value, const char* format = "%.4g") {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::optional<table::NumericTable> try_history(const fs::path& path,
                                               std::vector<std::string>& notes) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    return std::nullopt;
  }
  std::ifstream in(path);
  try {
    return table::read_numeric_csv(in, path.string());
  } catch (const std::exception& e) {
    notes.push_back(e.what());
    return std::nullopt;
  }
}

double peak_norm(const std::vector<Eigen::Vector3d>& series) {
  double peak = 0.0;
  for (const Eigen::Vector3d& v : series) {
    peak = std::max(peak, v.norm());
  }
  return peak;
}

double peak_norm_columns(const table::NumericTable& h, const char* prefix) {
  const std::string base(prefix);
  const int cx = h.find(base + "_x");
  const int cy = h.find(base + "_y");
  const int cz = h.find(base + "_z");
  if (cx < 0 || cy < 0 || cz < 0) {
    return std::nan("");
  }
  double peak = 0.0;
  for (std::size_t i = 0; i < h.row_count(); ++i) {
    const Eigen::Vector3d v(h.columns[static_cast<std::size_t>(cx)][i],
                            h.columns[static_cast<std::size_t>(cy)][i],
                            h.columns[static_cast<std::size_t>(cz)][i]);
    peak = std::max(peak, v.norm());
  }
  return peak;
}

/// Columns whose name passes `accept`, as plot series over time.
std::vector<Series>
series_where(const table::NumericTable& h,
             const std::function<bool(const std::string&, const std::string&)>& accept,
             const std::string& suffix = "", bool dashed = false) {
  std::vector<Series> series;
  for (std::size_t c = 1; c < h.names.size(); ++c) {
    if (accept(h.names[c], h.units[c])) {
      series.push_back({h.names[c] + suffix, h.columns[0], h.columns[c], "", dashed});
    }
  }
  return series;
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

const char* const kStyle =
    "<style>body{font-family:sans-serif;max-width:1100px;margin:1em auto;color:#222}"
    "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:3px 7px;"
    "font-size:13px}th{background:#eee}td.num{text-align:right;font-family:monospace}"
    ".pass{color:#070}.fail{color:#b00;font-weight:bold}.note{color:#a60}"
    "code{background:#f4f4f4}</style>\n";

// A script error anywhere on the page is recorded on the document element, where a headless
// browser's DOM dump (the report's browser test) finds it.
const char* const kScriptErrorRecorder =
    "<script>window.addEventListener(\"error\", function (e) {\n"
    "  document.documentElement.setAttribute(\"data-script-error\", String(e.message));\n"
    "});</script>\n";

std::string paper_table_header() {
  return "<table><tr><th>case</th><th>excitation</th><th>peak |F<sub>s</sub>| [N]</th>"
         "<th>peak |&Gamma;<sub>s</sub>| [N m]</th><th>peak pad pressure [psi]</th>"
         "<th>peak |&Omega;<sub>s</sub>'| [rad/s&sup2;]</th><th>peak |&Omega;<sub>s</sub>| "
         "[rad/s]</th><th>wall time [s]</th></tr>\n";
}

std::string cell(double value) {
  return "<td class=\"num\">" + (std::isfinite(value) ? number(value) : std::string("-")) + "</td>";
}

std::string paper_table_rows(const CaseData& d, const std::string& link) {
  std::ostringstream row;
  const std::string name =
      link.empty() ? html_escape(d.name)
                   : "<a href=\"" + html_escape(link) + "\">" + html_escape(d.name) + "</a>";
  row << "<tr><td>" << name << "</td><td>" << html_escape(d.excitation) << "</td>";
  if (d.history && d.signals) {
    const double force = peak_norm_columns(*d.history, "force_s");
    row << cell(std::isfinite(force) ? force : peak_norm_columns(*d.history, "f_s"))
        << cell(peak_norm_columns(*d.history, "gamma_s"))
        << cell(d.peak_pad_pressure ? *d.peak_pad_pressure / sizing::kPascalPerPsi : std::nan(""))
        << cell(peak_norm(d.signals->angular_acceleration))
        << cell(peak_norm(d.signals->rate_disturbance));
  } else {
    row << "<td colspan=\"5\">" << html_escape(d.status.empty() ? "no history" : d.status)
        << "</td>";
  }
  row << cell(d.wall_seconds > 0.0 ? d.wall_seconds : std::nan("")) << "</tr>\n";
  if (!d.reference.empty()) {
    const auto ref = [&d](const char* key) {
      const auto it = d.reference.find(key);
      return it == d.reference.end() ? std::nan("") : it->second;
    };
    row << "<tr><td><i>reference</i></td><td></td>" << cell(ref("peak_force"))
        << cell(ref("peak_torque")) << cell(ref("peak_pad_pressure_psi")) << cell(std::nan(""))
        << cell(std::nan("")) << "<td></td></tr>\n";
  }
  return row.str();
}

std::string sizing_table(const sizing::SizingReport& report) {
  std::ostringstream html;
  html << "<table><tr><th>sensor</th><th>axis</th><th>signal</th><th>value</th>"
          "<th>noise / threshold</th><th>ratio</th><th>margin [dB]</th><th>required</th>"
          "<th>result</th></tr>\n";
  for (const sizing::SensorCheck& check : report.checks) {
    const sizing::Margin& m = check.margin;
    html << "<tr><td>" << html_escape(check.sensor) << "</td><td>" << check.axis << "</td><td>"
         << html_escape(check.quantity) << "</td><td class=\"num\">"
         << number(m.signal * check.display_scale) << " " << html_escape(check.unit)
         << "</td><td class=\"num\">" << number(m.reference * check.display_scale) << " "
         << html_escape(check.unit) << "</td><td class=\"num\">" << number(m.ratio)
         << "</td><td class=\"num\">"
         << (std::isfinite(m.decibels) ? number(m.decibels, "%.1f") : "-inf")
         << "</td><td class=\"num\">" << number(m.required_ratio) << "</td><td class=\""
         << (!check.excited ? "\">n/a"
             : m.pass       ? "pass\">pass"
                            : "fail\">FAIL")
         << "</td></tr>\n";
  }
  html << "</table>\n<ul>\n";
  std::string previous;
  for (const sizing::SensorCheck& check : report.checks) {
    if (check.formula != previous) {
      html << "<li><b>" << html_escape(check.sensor) << "</b>: <code>" << html_escape(check.formula)
           << "</code></li>\n";
      previous = check.formula;
    }
  }
  html << "</ul>\n";
  return html.str();
}

} // namespace

CaseData load_case_data(const fs::path& case_dir, const sizing::SensorSuite& suite,
                        std::optional<double> summary_pad_peak) {
  CaseData d;
  d.case_dir = case_dir;
  d.name = case_dir.filename().string();
  try {
    const toml::table table = toml::parse_file((case_dir / "case.toml").string());
    if (const auto axes = table["excitation"]["axes"].value<std::string>()) {
      d.excitation = *axes;
    }
    for (const char* key : {"peak_force", "peak_torque", "peak_pad_pressure_psi"}) {
      if (const auto value = table["reference"][key].value<double>()) {
        d.reference[key] = *value;
      }
    }
  } catch (const std::exception& e) {
    d.notes.push_back(std::string("case.toml: ") + e.what());
  }
  std::error_code error;
  if (fs::is_regular_file(case_dir / "reference.toml", error)) {
    try {
      const toml::table table = toml::parse_file((case_dir / "reference.toml").string());
      for (const char* key : {"peak_force", "peak_torque", "peak_pad_pressure_psi"}) {
        if (const auto value = table[key].value<double>()) {
          d.reference[key] = *value;
        }
      }
    } catch (const std::exception& e) {
      d.notes.push_back(std::string("reference.toml: ") + e.what());
    }
  }
  const fs::path status = case_dir / "out" / "batch-status.json";
  if (fs::is_regular_file(status, error)) {
    try {
      std::ifstream in(status);
      const nlohmann::json json = nlohmann::json::parse(in);
      d.status =
          json.value("state", "") +
          (json.value("message", "").empty() ? std::string() : ": " + json.value("message", ""));
      d.wall_seconds = json.value("wall_seconds", 0.0);
    } catch (const std::exception& e) {
      d.notes.push_back(std::string("out/batch-status.json: ") + e.what());
    }
  }
  d.history = try_history(case_dir / "out" / "history.csv", d.notes);
  d.pads = try_history(case_dir / "out" / "pads.csv", d.notes);
  if (d.pads) {
    d.pad_map = load_pad_map(case_dir, *d.pads, d.notes);
  }
  for (const char* overlay : {"out/emm_history.csv", "reference/history.csv"}) {
    if (!d.overlay) {
      d.overlay = try_history(case_dir / overlay, d.notes);
      d.overlay_source = d.overlay ? overlay : "";
    }
  }
  d.liquid = load_liquid_pictures(case_dir, d.history, d.notes);
  d.peak_pad_pressure =
      d.pads ? std::optional<double>(sizing::peak_pad_pressure(*d.pads)) : summary_pad_peak;
  if (d.history) {
    try {
      d.signals = sizing::slosh_signals(*d.history, suite);
      d.sizing = sizing::size_sensors(d.name, *d.signals, suite, d.peak_pad_pressure);
    } catch (const std::exception& e) {
      d.notes.push_back(std::string("out/history.csv: ") + e.what());
    }
  }
  return d;
}

std::string case_report_html(const CaseData& d) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>sloshkit case "
       << html_escape(d.name) << "</title>\n"
       << kStyle << kScriptErrorRecorder << "</head><body>\n<h1>Case " << html_escape(d.name)
       << "</h1>\n<p>" << html_escape(d.case_dir.string())
       << (d.status.empty() ? "" : " &mdash; " + html_escape(d.status)) << "</p>\n";
  for (const std::string& problem : d.notes) {
    html << "<p class=\"note\">" << html_escape(problem) << "</p>\n";
  }
  html << "<h2>Peak slosh loads (the paper's table)</h2>\n"
       << paper_table_header() << paper_table_rows(d, "") << "</table>\n";
  if (d.liquid) {
    html << liquid_section_html(*d.liquid);
  }
  if (d.history) {
    const table::NumericTable& h = *d.history;
    const auto plot = [&html](const std::vector<Series>& series, const std::string& title,
                              const std::string& y_label) {
      if (!series.empty()) {
        html << svg_line_plot(series, {title, "time [s]", y_label, 720, 260});
      }
    };
    html << "<h2>Histories</h2>\n";
    plot(series_where(h,
                      [](const std::string& name, const std::string& unit) {
                        return unit == "N m" && (name.find("rw") != std::string::npos ||
                                                 starts_with(name, "gamma_cmd") ||
                                                 name.find("wheel") != std::string::npos);
                      }),
         "Wheel torque", "N m");
    plot(series_where(h,
                      [](const std::string& name, const std::string& unit) {
                        return starts_with(name, "omega_") && unit == "rad/s";
                      }),
         "Body rates", "rad/s");
    plot(series_where(h,
                      [](const std::string& name, const std::string&) {
                        return starts_with(name, "force_s_") || starts_with(name, "f_s_");
                      }),
         "Slosh force F_s", "N");
    std::vector<Series> torque = series_where(h, [](const std::string& name, const std::string&) {
      return starts_with(name, "gamma_s_");
    });
    if (d.overlay) {
      const std::vector<Series> model = series_where(
          *d.overlay,
          [](const std::string& name, const std::string&) { return starts_with(name, "gamma_s_"); },
          " (" + d.overlay_source + ")", true);
      torque.insert(torque.end(), model.begin(), model.end());
    }
    plot(torque,
         d.overlay ? "Slosh torque Gamma_s: CFD (solid) vs " + d.overlay_source + " (dashed)"
                   : "Slosh torque Gamma_s",
         "N m");
  } else {
    html << "<p>No out/history.csv: the case has not run.</p>\n";
  }
  if (d.pads && d.pads->columns.size() > 1) {
    std::vector<std::vector<double>> rows(d.pads->columns.begin() + 1, d.pads->columns.end());
    std::vector<std::string> labels(d.pads->names.begin() + 1, d.pads->names.end());
    html << "<h2>Pad pressure</h2>\n"
         << svg_heat_map(d.pads->columns[0], rows, labels,
                         "Pad pressure relative to tare (rows: pads, in file order)", "psi",
                         1.0 / sizing::kPascalPerPsi)
         << d.pad_map;
  }
  if (d.sizing) {
    html << "<h2>Sensor sizing</h2>\n" << sizing_table(*d.sizing);
  }
  html << "</body></html>\n";
  return html.str();
}

std::string batch_report_html(const std::string& title, const std::vector<CaseData>& cases,
                              const std::vector<std::string>& links) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html_escape(title)
       << "</title>\n"
       << kStyle << "</head><body>\n<h1>" << html_escape(title) << "</h1>\n<p>" << cases.size()
       << " cases.</p>\n<h2>Peak slosh loads per excitation (the paper's table)</h2>\n"
       << paper_table_header();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    html << paper_table_rows(cases[i], i < links.size() ? links[i] : "");
  }
  html << "</table>\n<h2>Sensor sizing over the batch</h2>\n"
       << "<p>Per case and sensor the smallest ratio over the axes that see the slosh (signal &gt; "
          "0), and its result.</p>\n<table><tr><th>case</th>";
  std::vector<std::string> sensors;
  for (const CaseData& d : cases) {
    if (d.sizing) {
      for (const auto& check : d.sizing->checks) {
        if (std::find(sensors.begin(), sensors.end(), check.sensor) == sensors.end()) {
          sensors.push_back(check.sensor);
        }
      }
    }
  }
  for (const std::string& sensor : sensors) {
    html << "<th>" << html_escape(sensor) << "</th>";
  }
  html << "</tr>\n";
  for (const CaseData& d : cases) {
    html << "<tr><td>" << html_escape(d.name) << "</td>";
    for (const std::string& sensor : sensors) {
      double worst = std::nan("");
      bool pass = true;
      if (d.sizing) {
        for (const auto& check : d.sizing->checks) {
          if (check.sensor == sensor && check.excited && !(check.margin.ratio >= worst)) {
            worst = check.margin.ratio;
            pass = check.margin.pass;
          }
        }
      }
      html << (std::isfinite(worst)
                   ? "<td class=\"" + std::string(pass ? "pass" : "fail") + "\">" +
                         number(worst, "%.3g") + (pass ? " pass" : " FAIL") + "</td>"
                   : std::string("<td>-</td>"));
    }
    html << "</tr>\n";
  }
  html << "</table>\n";
  for (const CaseData& d : cases) {
    if (d.sizing) {
      html << "<p>Formulas (as in every case page):</p>"
           << sizing_table(*d.sizing).substr(sizing_table(*d.sizing).find("<ul>"));
      break;
    }
  }
  html << "</body></html>\n";
  return html.str();
}

} // namespace sloshkit::cli::report
