#pragma once
// The "Liquid in the tank" section of a CFD case's report: the interface snapshots of
// out/vtk/interface.pvd drawn in three fixed views (interface_picture.hpp) at chosen times (the
// initial state, the peak wheel torque, the end of the run) and as an animation with a scrubber
// (plain HTML and JavaScript, no network; report.html#frame=N opens it at frame N + 1). Every
// picture is an SVG group defined once in the page and drawn with <use>, so the table and the
// animation share the bytes.
//
// Size: at most kMaximumFrames frames (evenly spaced over the snapshots, plus the chosen times),
// each view of a frame at most kPictureBytes (the smallest facets are left out beyond that, and the
// caption says so): at most about 42 x 3 x 48 kB = 6 MB for any run, so a long case's report stays
// under about 10 MB.

#include "report/interface_picture.hpp"

#include "sloshkit/table/numeric_csv.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sloshkit::cli::report {

constexpr std::size_t kMaximumFrames = 40;
constexpr std::size_t kPictureBytes = 48 * 1024;
constexpr int kPictureWidth = 300;
constexpr int kPictureHeight = 220;

struct LiquidFrame {
  double time = 0.0;                 ///< s
  std::string caption;               ///< time, manoeuvre phase, facets left out
  std::vector<std::string> pictures; ///< per view: an SVG group with id frame_id(frame, view)
};

struct LiquidPictures {
  std::vector<View> views;
  std::vector<std::string> outlines; ///< per view: the tank outline group, id "tank-<view>"
  std::vector<LiquidFrame> frames;
  /// Chosen times: (label, index into frames).
  std::vector<std::pair<std::string, std::size_t>> chosen;
  std::size_t bytes() const; ///< of all picture groups
};

/// The pictures of the case's snapshots, or nothing when the case has none. `history` (if read)
/// gives the time of the peak wheel torque. Problems (an unreadable snapshot, a case file that no
/// longer loads) become entries of `notes`.
std::optional<LiquidPictures>
load_liquid_pictures(const std::filesystem::path& case_dir,
                     const std::optional<table::NumericTable>& history,
                     std::vector<std::string>& notes);

/// The section's HTML (heading, the chosen-times table, the animation and its script).
std::string liquid_section_html(const LiquidPictures& pictures);

} // namespace sloshkit::cli::report
