// The report's liquid pictures (cli/src/report/liquid_pictures.hpp) against what is known without
// them:
// - the snapshot reader returns the polygons vof::write_interface_vtp wrote for a real case grid
//   (their count from reconstruct_interface + plane_polygon, the first polygon's vertices to the
//   12 digits the writer prints);
// - the tank outline's extent is the tank's: across the axis overall length x diameter, along the
//   axis a circle of radius R (the 32-gon inscribed in it), in pixels of the fitted scale (0.2 px:
//   the path is written to 0.1 px);
// - facets are drawn back to front and coloured by the side the viewer sees;
// - the size budget holds and keeps the largest facets;
// - a case with snapshots gets the section with every frame; a damaged snapshot becomes a note.
#include "report/liquid_pictures.hpp"
#include "report/wall_clip.hpp"

#include "interface_snapshot_case.hpp"

#include "sloshkit/vof_solver/plic.hpp"

#include "support/text_file.hpp"
#include "support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace sloshkit::cli::report {
namespace {

namespace fs = std::filesystem;

TEST(LiquidPictures, ReadsThePolygonsTheSolverWrote) {
  const test::SnapshotCase c;
  c.write_snapshots(2);
  const std::vector<SnapshotFile> files =
      read_snapshot_index(c.scratch.path() / "out" / "vtk" / "interface.pvd");
  ASSERT_EQ(files.size(), 2U);
  EXPECT_EQ(files[1].time, 0.5);
  const InterfaceSnapshot snapshot = read_interface_snapshot(files[1]);

  const std::vector<vof::InterfacePlane> planes = vof::reconstruct_interface(c.grid, c.fraction);
  std::size_t expected = 0;
  std::vector<Eigen::Vector3d> first;
  for (int k = 0; k < c.grid.cells.z(); ++k) {
    for (int j = 0; j < c.grid.cells.y(); ++j) {
      for (int i = 0; i < c.grid.cells.x(); ++i) {
        const std::vector<Eigen::Vector3d> polygon =
            vof::plane_polygon(planes[c.grid.cell_index(i, j, k)]);
        if (!polygon.empty() && expected++ == 0) {
          for (const Eigen::Vector3d& xi : polygon) {
            first.push_back(c.grid.origin + c.grid.spacing * (Eigen::Vector3d(i, j, k) + xi));
          }
        }
      }
    }
  }
  ASSERT_GT(expected, 100U);
  ASSERT_EQ(snapshot.polygons.size(), expected);
  ASSERT_EQ(snapshot.polygons[0].size(), first.size());
  for (std::size_t v = 0; v < first.size(); ++v) {
    EXPECT_LT((snapshot.polygons[0][v] - first[v]).norm(), 1e-12);
  }
  for (const Eigen::Vector3d& n : snapshot.normals) {
    EXPECT_NEAR(n.norm(), 1.0, 1e-9);
  }
  // A truncated file names itself.
  const std::string text = test_support::read_file(files[0].path);
  test_support::write_file(files[0].path, text.substr(0, text.size() / 2));
  const std::string message = test_support::thrown_message<std::invalid_argument>(
      [&] { read_interface_snapshot(files[0]); });
  EXPECT_NE(message.find("interface_0.vtp"), std::string::npos) << message;
}

// The bounding box of the numbers of an SVG path's d attributes ("M x y L x y ...").
Eigen::Vector4d path_box(const std::string& svg) {
  const std::string d = svg.substr(svg.find(" d=\"") + 4);
  const std::regex pair(R"(([-0-9.]+) ([-0-9.]+))");
  Eigen::Vector4d box(1e300, 1e300, -1e300, -1e300);
  for (auto it = std::sregex_iterator(d.begin(),
                                      d.begin() + static_cast<std::ptrdiff_t>(d.find('"')), pair);
       it != std::sregex_iterator(); ++it) {
    const double x = std::stod((*it)[1]);
    const double y = std::stod((*it)[2]);
    box = Eigen::Vector4d(std::min(box(0), x), std::min(box(1), y), std::max(box(2), x),
                          std::max(box(3), y));
  }
  return box;
}

TEST(LiquidPictures, TankOutlineHasTheTanksExtent) {
  const test::SnapshotCase c;
  const std::vector<View> views = tank_views(c.tank);
  const double length = c.tank.overall_length();
  const double diameter = 2.0 * c.tank.radius();

  const PictureFrame across = picture_frame(c.tank, views[1], 300, 220);
  EXPECT_NEAR(across.scale, std::min(288.0 / length, 208.0 / diameter), 1e-9);
  const Eigen::Vector4d box = path_box(tank_outline_group(c.tank, across, "t"));
  std::printf("across the axis: outline %.2f x %.2f px, tank %.2f x %.2f px, tolerance 0.2 px\n",
              box(2) - box(0), box(3) - box(1), length * across.scale, diameter * across.scale);
  EXPECT_NEAR(box(2) - box(0), length * across.scale, 0.2);
  EXPECT_NEAR(box(3) - box(1), diameter * across.scale, 0.2);

  const PictureFrame axial = picture_frame(c.tank, views[0], 300, 220);
  const std::string outline = tank_outline_group(c.tank, axial, "t");
  const std::string d = outline.substr(outline.find(" d=\"") + 4);
  const std::regex pair(R"(([-0-9.]+) ([-0-9.]+))");
  const double radius = c.tank.radius() * axial.scale;
  double farthest = 0.0;
  std::set<long> directions_on_the_circle; // by angle, in 1/64 turns
  for (auto it = std::sregex_iterator(d.begin(),
                                      d.begin() + static_cast<std::ptrdiff_t>(d.find('"')), pair);
       it != std::sregex_iterator(); ++it) {
    const double dx = std::stod((*it)[1]) - axial.offset.x();
    const double dy = std::stod((*it)[2]) - axial.offset.y();
    const double r = std::hypot(dx, dy);
    farthest = std::max(farthest, r);
    if (r > radius - 0.2) {
      directions_on_the_circle.insert(
          std::lround(std::atan2(dy, dx) / (2.0 * 3.14159265358979) * 64.0));
    }
  }
  std::printf("along the axis: outline radius %.2f px (tank %.2f px), %zu of 32 ring directions "
              "on it\n",
              farthest, radius, directions_on_the_circle.size());
  // The outline is the largest section's 32-gon inscribed in the circle: all its vertices on it,
  // none beyond.
  EXPECT_NEAR(farthest, radius, 0.2);
  EXPECT_GE(directions_on_the_circle.size(), 32U);
}

TEST(LiquidPictures, FacetsAreDrawnBackToFrontAndColouredByTheSideSeen) {
  const test::SnapshotCase c;
  const PictureFrame across = picture_frame(c.tank, tank_views(c.tank)[1], 300, 220);
  // The across view looks down -q (z for an x tank): z is towards the viewer.
  const Eigen::Vector3d centre = c.tank.spec().centre;
  const auto square = [&](double z, double half) {
    std::vector<Eigen::Vector3d> s;
    for (const Eigen::Vector2d& corner : {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1),
                                          Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1)}) {
      s.push_back(centre + Eigen::Vector3d(half * corner.x(), half * corner.y(), z));
    }
    return s;
  };
  InterfaceSnapshot snapshot;
  snapshot.polygons = {square(0.01, 0.01), square(-0.01, 0.02)}; // near one first
  snapshot.normals = {-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
  const FacetPicture picture = interface_facets_group(snapshot, across, "g", 1 << 20);
  EXPECT_EQ(picture.drawn, 2U);
  const std::regex shade(R"re(class="q(\d+)")re");
  std::vector<int> classes;
  for (auto it = std::sregex_iterator(picture.svg.begin(), picture.svg.end(), shade);
       it != std::sregex_iterator(); ++it) {
    classes.push_back(std::stoi((*it)[1]));
  }
  ASSERT_EQ(classes.size(), 2U);
  EXPECT_LT(classes[0], 8); // far square first, its normal (out of the liquid) towards the viewer
  EXPECT_GE(classes[1], 8); // near square last, seen through the liquid
}

TEST(LiquidPictures, SizeBudgetKeepsTheLargestFacets) {
  const test::SnapshotCase c;
  const PictureFrame across = picture_frame(c.tank, tank_views(c.tank)[1], 300, 220);
  InterfaceSnapshot snapshot;
  const Eigen::Vector3d centre = c.tank.spec().centre;
  for (int i = 0; i < 2000; ++i) { // small triangles along the axis
    const Eigen::Vector3d at = centre + Eigen::Vector3d(-0.07 + 7e-5 * i, 0.001 * (i % 30), 0);
    snapshot.polygons.push_back(
        {at, at + Eigen::Vector3d(0.002, 0, 0), at + Eigen::Vector3d(0, 0.002, 0)});
    snapshot.normals.push_back(Eigen::Vector3d::UnitZ());
  }
  snapshot.polygons.push_back(
      {centre, centre + Eigen::Vector3d(0.03, 0, 0), centre + Eigen::Vector3d(0, 0.03, 0)});
  snapshot.normals.push_back(Eigen::Vector3d::UnitZ());
  const FacetPicture picture = interface_facets_group(snapshot, across, "g", 4096);
  std::printf("budget 4096 bytes: %zu bytes, %zu of %zu facets\n", picture.svg.size(),
              picture.drawn, picture.facets);
  EXPECT_LE(picture.svg.size(), 4096U);
  EXPECT_LT(picture.drawn, picture.facets);
  EXPECT_GT(picture.drawn, 100U);
  const int big = static_cast<int>(std::lround(0.03 * across.scale)); // its projected legs
  EXPECT_NE(picture.svg.find("l" + std::to_string(big) + " 0"), std::string::npos) << big;
}

TEST(LiquidPictures, WallClipLeavesFacetsOutsideByAtMostTheSagitta) {
  const test::SnapshotCase c;
  const double r = c.tank.radius();
  // Facets in the mid cross-section (axial 0), as (radial p, transverse q) rectangles.
  const auto facet = [&](double p0, double p1, double q_half) {
    std::vector<Eigen::Vector3d> f;
    for (const Eigen::Vector2d& pq : {Eigen::Vector2d(p0, -q_half), Eigen::Vector2d(p1, -q_half),
                                      Eigen::Vector2d(p1, q_half), Eigen::Vector2d(p0, q_half)}) {
      f.push_back(c.tank.to_body(Eigen::Vector3d(0.0, pq.x(), pq.y())));
    }
    return f;
  };
  InterfaceSnapshot snapshot;
  snapshot.polygons = {facet(r - 0.004, r + 0.004, 0.003), facet(r + 0.001, r + 0.005, 0.003),
                       facet(r - 0.010, r - 0.004, 0.003)};
  snapshot.normals.assign(3, Eigen::Vector3d::UnitY());
  const std::vector<Eigen::Vector3d> inside = snapshot.polygons[2];
  clip_facets_to_wall(snapshot, c.tank);
  ASSERT_EQ(snapshot.polygons.size(), 2U); // the facet wholly outside is gone
  double outside = 0.0;
  for (const Eigen::Vector3d& v : snapshot.polygons[0]) {
    outside = std::max(outside, c.tank.signed_distance(v));
  }
  // Clipped at the tangent plane p = R: the corners at q = +-3 mm are outside the circle by
  // sqrt(R^2 + q^2) - R ~ q^2 / (2 R).
  const double sagitta = std::hypot(r, 0.003) - r;
  std::printf("clipped facet: at most %.4g m outside the wall, sagitta %.4g m\n", outside, sagitta);
  EXPECT_LE(outside, sagitta * (1.0 + 1e-6));
  EXPECT_GT(outside, 0.5 * sagitta);       // clipped at the wall, not inside it
  EXPECT_EQ(snapshot.polygons[1], inside); // a facet inside the tank is untouched
}

TEST(LiquidPictures, ACaseWithSnapshotsGetsTheSectionAndADamagedOneANote) {
  const test::SnapshotCase c;
  c.write_snapshots(5);
  std::vector<std::string> notes;
  const std::optional<LiquidPictures> pictures =
      load_liquid_pictures(c.scratch.path(), std::nullopt, notes);
  ASSERT_TRUE(pictures.has_value()) << (notes.empty() ? "" : notes.front());
  EXPECT_EQ(pictures->frames.size(), 5U);
  ASSERT_EQ(pictures->chosen.size(), 2U); // initial state, end of the run (no history)
  EXPECT_EQ(pictures->chosen[1].second, 4U);
  EXPECT_NE(pictures->frames[2].caption.find("t = 1.00 s, first pulse"), std::string::npos)
      << pictures->frames[2].caption;
  const std::string html = liquid_section_html(*pictures);
  for (const char* id : {"id=\"f4iso\"", "id=\"tank-axial\"", "id=\"liquid-use-across\""}) {
    EXPECT_NE(html.find(id), std::string::npos) << id;
  }

  test_support::write_file(c.scratch.path() / "out" / "vtk" / "interface_3.vtp", "<VTKFile>");
  EXPECT_FALSE(load_liquid_pictures(c.scratch.path(), std::nullopt, notes).has_value());
  ASSERT_EQ(notes.size(), 1U);
  EXPECT_NE(notes[0].find("interface_3.vtp"), std::string::npos) << notes[0];
}

} // namespace
} // namespace sloshkit::cli::report
