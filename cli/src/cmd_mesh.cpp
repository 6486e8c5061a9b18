// `slosh mesh <case> [--output DIR] [--surface-edge EDGE]`: builds the tank, its cut-cell grid
// and the initial liquid of a case, prints what they measure, and writes
//   resolved.toml  the case with defaults, program version and thread count
//   tank.stl, tank.off, tank.vtp   the triangulated tank surface (CGAL), metres
//   grid.vti       per-cell open-volume fraction, apertures, wall area and normal, liquid fraction
//   mesh.json      the printed numbers, SI units
// All files are written only once everything has been computed (OutputFiles).
#include "command_support.hpp"
#include "commands.hpp"
#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/cli/mesher_inputs.hpp"
#include "sloshkit/cli/output_files.hpp"
#include "sloshkit/mesher/summary.hpp"
#include "sloshkit/mesher/surface_mesh.hpp"
#include "sloshkit/mesher/vtk_output.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace sloshkit::cli {
namespace {

struct MeshOptions {
  std::string case_directory;
  std::string output;
  double surface_edge = 0.0;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const char* head_name(HeadKind head) {
  switch (head) {
  case HeadKind::torispherical:
    return "torispherical";
  case HeadKind::hemispherical:
    return "hemispherical";
  case HeadKind::ellipsoidal:
    return "ellipsoidal";
  case HeadKind::flat:
    return "flat";
  }
  return "";
}

const char* state_name(InitialState state) {
  switch (state) {
  case InitialState::settled:
    return "settled";
  case InitialState::both_ends:
    return "both_ends";
  case InitialState::menisci:
    return "menisci";
  case InitialState::region:
    return "region";
  }
  return "";
}

std::string describe_tank(const TankSpec& tank) {
  char text[256];
  if (tank.shape == TankShape::sphere) {
    std::snprintf(text, sizeof text, "sphere, inside diameter %.3f mm", tank.diameter * 1e3);
    return text;
  }
  std::snprintf(text, sizeof text,
                "cylinder, inside diameter %.3f mm, straight length %.3f mm, %s heads",
                tank.diameter * 1e3, tank.straight_length * 1e3, head_name(tank.head));
  std::string out = text;
  if (tank.head == HeadKind::torispherical) {
    std::snprintf(text, sizeof text, " (dish %.4g D, knuckle %.4g D)", tank.dish_factor,
                  tank.knuckle_factor);
    out += text;
  }
  const char* axes[] = {"x", "y", "z"};
  return out + ", axis " + axes[static_cast<int>(tank.axis)];
}

/// Relative to the working directory when below it, else absolute.
std::string shown_path(const std::filesystem::path& path) {
  const std::filesystem::path relative = std::filesystem::proximate(path);
  return relative.empty() || *relative.begin() == ".." ? path.string() : relative.string();
}

void run_mesh(const MeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Case the_case = load_case(options.case_directory);
  const ProgramInfo program = prepare_program(the_case);
  const mesher::Tank tank = make_tank(the_case);

  const auto grid_start = std::chrono::steady_clock::now();
  mesher::SmallCellReport closed;
  const mesher::CutCellGrid grid = build_case_grid(the_case, tank, &closed);
  const double grid_seconds = seconds_since(grid_start);

  const auto fill_start = std::chrono::steady_clock::now();
  const InitialLiquid liquid = initial_liquid(the_case, tank);
  const std::vector<double> fraction = initial_liquid_fraction(liquid, tank, grid);
  const double fill_seconds = seconds_since(fill_start);
  const mesher::MeshSummary summary = mesher::summarize_mesh(tank, grid, fraction, liquid.volume);

  const auto surface_start = std::chrono::steady_clock::now();
  const double edge = options.surface_edge > 0.0
                          ? options.surface_edge
                          : std::min(the_case.grid.cell_size, 0.25 * the_case.tank.diameter);
  const mesher::TankSurfaceMesh surface(tank, edge);
  const double surface_volume = surface.enclosed_volume();
  const double surface_seconds = seconds_since(surface_start);

  const double liquid_mass = liquid.volume * the_case.fluid.liquid_density;
  const double compute_seconds = seconds_since(start);

  nlohmann::ordered_json json;
  json["program"] = {{"version", program.version},
                     {"git_version", program.git_version},
                     {"openmp_threads", program.openmp_threads}};
  json["case"] = the_case.file.string();
  json["tank"] = {{"volume_m3", summary.tank_volume},
                  {"lower_head_depth_m", summary.lower_head_depth},
                  {"upper_head_depth_m", summary.upper_head_depth},
                  {"overall_length_m", summary.overall_length}};
  json["liquid"] = {{"state", state_name(the_case.initial.state)},
                    {"volume_m3", liquid.volume},
                    {"mass_kg", liquid_mass},
                    {"volume_on_grid_m3", summary.liquid_volume_on_grid}};
  json["grid"] = {
      {"spacing_m", summary.spacing},
      {"cells", {summary.grid_cells.x(), summary.grid_cells.y(), summary.grid_cells.z()}},
      {"origin_m", {grid.origin.x(), grid.origin.y(), grid.origin.z()}},
      {"cell_count", summary.cell_count},
      {"open_cell_count", summary.open_cell_count},
      {"cut_cell_count", summary.cut_cell_count},
      {"smallest_cut_fraction", summary.smallest_cut_fraction},
      {"open_volume_m3", summary.grid_open_volume},
      {"tiny_cell_threshold", the_case.grid.tiny_cell_threshold},
      {"tiny_cells_closed", closed.cells_closed},
      {"tiny_cell_volume_removed_m3", closed.volume_removed}};
  json["surface"] = {{"edge_length_m", edge},
                     {"vertices", surface.vertex_count()},
                     {"triangles", surface.triangle_count()},
                     {"closed", surface.is_closed()},
                     {"enclosed_volume_m3", surface_volume},
                     {"area_m2", surface.area()}};
  json["seconds"] = {{"grid", grid_seconds},
                     {"fill", fill_seconds},
                     {"surface", surface_seconds},
                     {"total_before_writing", compute_seconds}};

  const auto write_start = std::chrono::steady_clock::now();
  OutputFiles files(output_directory(the_case, options.output));
  stage_resolved_toml(files, the_case, program);
  files.stage("tank.stl", [&](std::ostream& out) { surface.write_stl(out); });
  files.stage("tank.off", [&](std::ostream& out) { surface.write_off(out); });
  files.stage("tank.vtp", [&](std::ostream& out) {
    mesher::write_vtp(out, surface.vertices(), surface.triangles());
  });
  files.stage("grid.vti", [&](std::ostream& out) { mesher::write_vti(out, grid, &fraction); });
  files.stage("mesh.json", [&](std::ostream& out) { out << json.dump(2) << "\n"; });
  files.commit();
  const double write_seconds = seconds_since(write_start);

  const double relative_grid = summary.grid_open_volume / summary.tank_volume - 1.0;
  const double relative_liquid = summary.liquid_volume_on_grid / liquid.volume - 1.0;
  const double relative_surface = surface_volume / summary.tank_volume - 1.0;
  std::printf("case     %s\n", the_case.file.string().c_str());
  std::printf("tank     %s\n", describe_tank(the_case.tank).c_str());
  std::printf("         volume %.6f L (analytic), head depth %.6f mm, overall length %.6f mm\n",
              summary.tank_volume * 1e3, summary.lower_head_depth * 1e3,
              summary.overall_length * 1e3);
  if (the_case.initial.fill_ratio) {
    std::printf("liquid   %s, fill %.4g %%: %.6f L, %.6f kg\n", state_name(the_case.initial.state),
                *the_case.initial.fill_ratio * 100.0, liquid.volume * 1e3, liquid_mass);
  } else {
    std::printf("liquid   region: %.6f L, %.6f kg\n", liquid.volume * 1e3, liquid_mass);
  }
  std::printf("grid     %.6g mm cells, %d x %d x %d = %zu cells: %zu open, %zu cut\n",
              summary.spacing * 1e3, summary.grid_cells.x(), summary.grid_cells.y(),
              summary.grid_cells.z(), summary.cell_count, summary.open_cell_count,
              summary.cut_cell_count);
  std::printf("         open volume %.6f L (%+.2e relative to analytic); liquid on grid %.6f L "
              "(%+.2e)\n",
              summary.grid_open_volume * 1e3, relative_grid, summary.liquid_volume_on_grid * 1e3,
              relative_liquid);
  std::printf("         tiny cells (open fraction < %.3g) closed: %zu, %.3e L removed\n",
              the_case.grid.tiny_cell_threshold, closed.cells_closed, closed.volume_removed * 1e3);
  std::printf("surface  %zu triangles at edge %.6g mm, %s, enclosed volume %.6f L (%+.2e)\n",
              surface.triangle_count(), edge * 1e3, surface.is_closed() ? "closed" : "NOT closed",
              surface_volume * 1e3, relative_surface);
  std::printf("wrote    %s/{resolved.toml, tank.stl, tank.off, tank.vtp, grid.vti, mesh.json}\n",
              shown_path(files.directory()).c_str());
  std::printf("time     %.2f s (grid %.2f s, fill %.2f s, surface %.2f s, writing %.2f s), %d "
              "OpenMP threads\n",
              seconds_since(start), grid_seconds, fill_seconds, surface_seconds, write_seconds,
              program.openmp_threads);
}

} // namespace

void add_mesh_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "mesh", "Mesh a case's tank: volumes, cut-cell grid, initial liquid; write out/ files");
  auto options = std::make_shared<MeshOptions>();
  command->add_option("case", options->case_directory, "case directory (holding case.toml)")
      ->required();
  command->add_option("-o,--output", options->output,
                      "output directory (default: the case's output.directory)");
  command
      ->add_option("--surface-edge", options->surface_edge,
                   "edge length of the STL/OFF surface triangles, m (default: grid.cell_size)")
      ->check(CLI::PositiveNumber);
  command->callback([options] { run_mesh(*options); });
}

} // namespace sloshkit::cli
