// The liquid pictures of a CFD case's report (see liquid_pictures.hpp).
#include "report/liquid_pictures.hpp"

#include "report/svg_plot.hpp"
#include "report/wall_clip.hpp"

#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/mesher_inputs.hpp"
#include "sloshkit/coupling/manoeuvre.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace sloshkit::cli::report {
namespace fs = std::filesystem;

namespace {

std::string frame_id(std::size_t frame, const View& view) {
  return "f" + std::to_string(frame) + view.id;
}

// The phase of a bang-stop-bang manoeuvre at `time` ("" for other excitations).
std::string manoeuvre_phase(const Case& the_case, double time) {
  const ExcitationSpec& e = the_case.excitation;
  if (e.kind != ExcitationKind::bang_stop_bang || !e.t_dur || !e.t_dwell) {
    return "";
  }
  coupling::BangStopBang manoeuvre;
  manoeuvre.torque = e.torque;
  manoeuvre.duration = *e.t_dur;
  manoeuvre.dwell = *e.t_dwell;
  manoeuvre.start_time = e.start;
  const std::array<double, 4> switches = manoeuvre.switch_times();
  static const char* const phases[] = {"before the manoeuvre", "first pulse", "coast",
                                       "second pulse", "after the manoeuvre"};
  const auto after = std::upper_bound(switches.begin(), switches.end(), time);
  return phases[after - switches.begin()];
}

// Time of the largest |wheel torque| in the history (NaN when it has no gamma_rw_* columns).
double peak_wheel_torque_time(const std::optional<table::NumericTable>& history) {
  if (!history) {
    return std::nan("");
  }
  const int x = history->find("gamma_rw_x");
  const int y = history->find("gamma_rw_y");
  const int z = history->find("gamma_rw_z");
  if (x < 0 || y < 0 || z < 0) {
    return std::nan("");
  }
  double peak = -1.0;
  double when = std::nan("");
  for (std::size_t i = 0; i < history->row_count(); ++i) {
    const double norm = std::hypot(history->columns[static_cast<std::size_t>(x)][i],
                                   history->columns[static_cast<std::size_t>(y)][i],
                                   history->columns[static_cast<std::size_t>(z)][i]);
    if (norm > peak) {
      peak = norm;
      when = history->columns[0][i];
    }
  }
  return when;
}

std::size_t nearest(const std::vector<SnapshotFile>& files, double time) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < files.size(); ++i) {
    if (std::abs(files[i].time - time) < std::abs(files[best].time - time)) {
      best = i;
    }
  }
  return best;
}

std::string seconds(double time) {
  char text[32];
  std::snprintf(text, sizeof text, "t = %.2f s", time);
  return text;
}

} // namespace

std::size_t LiquidPictures::bytes() const {
  std::size_t total = 0;
  for (const std::string& outline : outlines) {
    total += outline.size();
  }
  for (const LiquidFrame& frame : frames) {
    for (const std::string& picture : frame.pictures) {
      total += picture.size();
    }
  }
  return total;
}

std::optional<LiquidPictures>
load_liquid_pictures(const fs::path& case_dir, const std::optional<table::NumericTable>& history,
                     std::vector<std::string>& notes) {
  const fs::path pvd = case_dir / "out" / "vtk" / "interface.pvd";
  std::error_code error;
  if (!fs::is_regular_file(pvd, error)) {
    return std::nullopt;
  }
  try {
    const Case the_case = load_case(case_dir);
    const mesher::Tank tank = make_tank(the_case);
    const std::vector<SnapshotFile> files = read_snapshot_index(pvd);

    // Evenly spaced frames over the snapshots, and the chosen times among them.
    std::set<std::size_t> selected;
    const std::size_t step = (files.size() + kMaximumFrames - 1) / kMaximumFrames;
    for (std::size_t i = 0; i < files.size(); i += step) {
      selected.insert(i);
    }
    const double peak_time = peak_wheel_torque_time(history);
    std::vector<std::pair<std::string, std::size_t>> chosen = {{"initial state", 0}};
    if (std::isfinite(peak_time)) {
      chosen.emplace_back("peak wheel torque", nearest(files, peak_time));
    }
    chosen.emplace_back("end of the run", files.size() - 1);
    for (std::size_t c = 1; c < chosen.size();) { // one row per snapshot, its labels joined
      const auto same =
          std::find_if(chosen.begin(), chosen.begin() + static_cast<std::ptrdiff_t>(c),
                       [&](const auto& e) { return e.second == chosen[c].second; });
      if (same != chosen.begin() + static_cast<std::ptrdiff_t>(c)) {
        same->first += ", " + chosen[c].first;
        chosen.erase(chosen.begin() + static_cast<std::ptrdiff_t>(c));
      } else {
        ++c;
      }
    }
    for (const auto& c : chosen) {
      selected.insert(c.second);
    }

    LiquidPictures pictures;
    pictures.views = tank_views(tank);
    std::vector<PictureFrame> frames;
    for (const View& view : pictures.views) {
      frames.push_back(picture_frame(tank, view, kPictureWidth, kPictureHeight));
      pictures.outlines.push_back(tank_outline_group(tank, frames.back(), "tank-" + view.id));
    }
    for (const std::size_t file : selected) {
      InterfaceSnapshot snapshot = read_interface_snapshot(files[file]);
      clip_facets_to_wall(snapshot, tank);
      LiquidFrame frame;
      frame.time = snapshot.time;
      const std::string phase = manoeuvre_phase(the_case, snapshot.time);
      frame.caption = seconds(snapshot.time) + (phase.empty() ? "" : ", " + phase);
      std::size_t fewest_drawn = snapshot.polygons.size();
      for (std::size_t v = 0; v < frames.size(); ++v) {
        FacetPicture picture = interface_facets_group(
            snapshot, frames[v], frame_id(pictures.frames.size(), pictures.views[v]),
            kPictureBytes);
        fewest_drawn = std::min(fewest_drawn, picture.drawn);
        frame.pictures.push_back(std::move(picture.svg));
      }
      if (fewest_drawn < snapshot.polygons.size()) {
        frame.caption +=
            " (the smallest facets left out for size: " + std::to_string(fewest_drawn) + " of " +
            std::to_string(snapshot.polygons.size()) + " drawn)";
      }
      pictures.frames.push_back(std::move(frame));
    }
    for (auto& c : chosen) { // snapshot index -> frame index
      c.second = static_cast<std::size_t>(std::distance(selected.begin(), selected.find(c.second)));
    }
    pictures.chosen = chosen;
    return pictures;
  } catch (const std::exception& e) {
    notes.push_back("interface pictures: " + std::string(e.what()));
    return std::nullopt;
  }
}

std::string liquid_section_html(const LiquidPictures& pictures) {
  std::ostringstream html;
  html << "<h2>Liquid in the tank</h2>\n<p>The PLIC interface of the snapshots in "
          "<code>out/vtk/interface_*.vtp</code> (one facet per interface cell), seen in three "
          "fixed views inside the tank outline (grey): <span style=\"color:#6eafeb\">light "
          "blue</span> where the liquid surface is seen from the gas, <span "
          "style=\"color:#194696\">dark blue</span> where it is seen through the liquid; shaded "
          "by the facet normal.</p>\n";
  html << "<style>" << facet_shade_css() << "</style>\n";
  // Every picture once, in a zero-size SVG; the visible pictures <use> them.
  html << "<svg width=\"0\" height=\"0\" style=\"position:absolute\" aria-hidden=\"true\"><defs>";
  for (const std::string& outline : pictures.outlines) {
    html << outline;
  }
  for (const LiquidFrame& frame : pictures.frames) {
    for (const std::string& picture : frame.pictures) {
      html << picture << "\n";
    }
  }
  html << "</defs></svg>\n";
  const auto picture = [&](std::size_t frame, std::size_t view, const std::string& use_id) {
    const View& v = pictures.views[view];
    std::ostringstream svg;
    svg << "<svg class=\"liquid\" width=\"" << kPictureWidth << "\" height=\"" << kPictureHeight
        << "\" viewBox=\"0 0 " << kPictureWidth << " " << kPictureHeight << "\"><use href=\"#tank-"
        << v.id << "\"/><use " << (use_id.empty() ? "" : "id=\"" + use_id + "\" ") << "href=\"#"
        << frame_id(frame, v) << "\"/></svg>";
    return svg.str();
  };
  html << "<table class=\"liquid\"><tr><th></th>";
  for (const View& view : pictures.views) {
    html << "<th>" << html_escape(view.description) << "</th>";
  }
  html << "</tr>\n";
  for (const auto& [label, frame] : pictures.chosen) {
    html << "<tr><th>" << html_escape(label) << "<br><small>"
         << html_escape(pictures.frames[frame].caption) << "</small></th>";
    for (std::size_t v = 0; v < pictures.views.size(); ++v) {
      html << "<td>" << picture(frame, v, "") << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</table>\n<h3>Animation</h3>\n<div id=\"liquid-scrubber\"><button type=\"button\" "
          "id=\"liquid-play\">play</button> <input type=\"range\" id=\"liquid-frame\" min=\"0\" "
          "max=\""
       << pictures.frames.size() - 1
       << "\" value=\"0\" style=\"width:420px\"> <span id=\"liquid-caption\"></span><br>";
  for (std::size_t v = 0; v < pictures.views.size(); ++v) {
    html << picture(0, v, "liquid-use-" + pictures.views[v].id);
  }
  html << "</div>\n<script>\n(function () {\n  var captions = [";
  for (std::size_t f = 0; f < pictures.frames.size(); ++f) {
    std::string caption;
    for (const char c : pictures.frames[f].caption) { // a JavaScript string literal
      caption += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    }
    html << (f == 0 ? "" : ",") << "\n    \"" << caption << "\"";
  }
  html << "];\n  var views = [";
  for (std::size_t v = 0; v < pictures.views.size(); ++v) {
    html << (v == 0 ? "" : ", ") << "\"" << pictures.views[v].id << "\"";
  }
  html << "];\n"
          "  var range = document.getElementById(\"liquid-frame\");\n"
          "  var caption = document.getElementById(\"liquid-caption\");\n"
          "  var play = document.getElementById(\"liquid-play\");\n"
          "  var timer = null;\n"
          "  function show(i) {\n"
          "    range.value = String(i);\n"
          "    views.forEach(function (v) {\n"
          "      document.getElementById(\"liquid-use-\" + v).setAttribute(\"href\", \"#f\" + i + "
          "v);\n"
          "    });\n"
          "    caption.textContent = \"frame \" + (i + 1) + \" of \" + captions.length + \": \" + "
          "captions[i];\n"
          "  }\n"
          "  range.addEventListener(\"input\", function () { show(Number(range.value)); });\n"
          "  play.addEventListener(\"click\", function () {\n"
          "    if (timer !== null) { clearInterval(timer); timer = null; play.textContent = "
          "\"play\"; return; }\n"
          "    play.textContent = \"pause\";\n"
          "    timer = setInterval(function () { show((Number(range.value) + 1) % "
          "captions.length); }, 250);\n"
          "  });\n"
          "  var start = /frame=(\\d+)/.exec(location.hash);\n"
          "  show(start ? Math.min(Number(start[1]), captions.length - 1) : 0);\n"
          "  document.body.setAttribute(\"data-liquid-frames\", String(captions.length));\n"
          "})();\n</script>\n";
  return html.str();
}

} // namespace sloshkit::cli::report
