// The private plane-geometry and quadrature kernels of the mesher against exact answers:
// disk-rectangle areas and arcs on tilings of the plane, polygon-disk areas, Gauss-Kronrod with the
// endpoint-smoothing substitution on square-root singularities.

#include "sloshkit/mesher/polygon_clip.hpp"

#include "quadrature.hpp"
#include "section_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace sloshkit::mesher::detail;

namespace {
constexpr double pi = 3.14159265358979323846;
}

TEST(MesherSectionGeometry, TilingOfThePlaneRecoversTheDiskAndCircle) {
  const double rho = 1.0;
  const double h = 0.37;
  double area = 0.0, moment_p = 0.0, angle = 0.0, cosine = 0.0;
  for (int i = -4; i < 4; ++i) {
    for (int j = -4; j < 4; ++j) {
      const Rectangle rect{0.1 + i * h, 0.1 + (i + 1) * h, -0.05 + j * h, -0.05 + (j + 1) * h};
      const AreaMoments section = rectangle_disk(rect, rho);
      area += section.area;
      moment_p += section.moment_p;
      const ArcMoments arc = circle_in_rectangle(rect, rho);
      angle += arc.angle;
      cosine += arc.integral_cos;
    }
  }
  std::printf("tiling: disk area error %.3g, arc angle error %.3g (tolerance 1e-14)\n",
              std::abs(area - pi), std::abs(angle - 2.0 * pi));
  EXPECT_NEAR(area, pi, 1e-14);
  EXPECT_NEAR(moment_p, 0.0, 1e-14);
  EXPECT_NEAR(angle, 2.0 * pi, 1e-14);
  EXPECT_NEAR(cosine, 0.0, 1e-14);
}

TEST(MesherSectionGeometry, RectangleDiskEqualsPolygonDisk) {
  for (int n = 0; n < 200; ++n) {
    const double p0 = -1.2 + 0.011 * n;
    const double q0 = 0.9 - 0.0097 * n;
    const Rectangle rect{p0, p0 + 0.31, q0, q0 + 0.23};
    const std::vector<Eigen::Vector2d> polygon = {
        {rect.p0, rect.q0}, {rect.p1, rect.q0}, {rect.p1, rect.q1}, {rect.p0, rect.q1}};
    ASSERT_NEAR(rectangle_disk(rect, 1.0).area, polygon_disk_area(polygon, 1.0), 1e-15) << n;
  }
  // Half-plane clipping of a unit square through its centre halves its area.
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(
      polygon_area(sloshkit::mesher::clipped_by_plane(square, Eigen::Vector2d(1.0, 1.0), 1.0)), 0.5,
      1e-15);
}

// The one-plane clip shared with the solver's cut cells, where the plane cuts edges: the unit
// square keeps x <= 0.25 (area 0.25, exact in binary); in 3D the square in z = 0 keeps
// x + y <= 0.5, the triangle (0, 0, 0), (0.5, 0, 0), (0, 0.5, 0) in the square's vertex order.
TEST(MesherSectionGeometry, OnePlaneClipKeepsTheInnerSideIn2DAnd3D) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(
      polygon_area(sloshkit::mesher::clipped_by_plane(square, Eigen::Vector2d(1.0, 0.0), 0.25)),
      0.25);
  const std::vector<Eigen::Vector3d> face = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<Eigen::Vector3d> corner =
      sloshkit::mesher::clipped_by_plane(face, Eigen::Vector3d(1.0, 1.0, 0.0), 0.5);
  ASSERT_EQ(corner.size(), 3U);
  EXPECT_EQ(corner[0], Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_EQ(corner[1], Eigen::Vector3d(0.5, 0.0, 0.0));
  EXPECT_EQ(corner[2], Eigen::Vector3d(0.0, 0.5, 0.0));
}

TEST(MesherSectionGeometry, SmoothedKronrodHandlesSquareRootEndpoints) {
  const auto root = [](double x) { return std::sqrt(x * (1.0 - x)); };
  const double value = integrate_smoothed(root, 0.0, 1.0, 1e-15, 0.0);
  std::printf("int sqrt(x(1-x)) dx: measured error %.3g, tolerance 1e-14\n",
              std::abs(value - pi / 8.0));
  EXPECT_NEAR(value, pi / 8.0, 1e-14);
  const auto three_halves = [](double x) { return std::pow(x, 1.5); };
  EXPECT_NEAR(integrate(three_halves, 0.0, 1.0, 1e-15, 0.0), 0.4, 1e-14);
}

// The evaluation budget: sin(1e3 x) (160 periods) converges well inside it, to the exact
// (1 - cos 1e3) / 1e3 within 1e-13 (about 100 rules of 1e-16 round-off each); sin(1e7 x) (1.6e6
// periods, at least one rule each) cannot, and ends in UnresolvedGeometryError instead of running
// on for millions of rules.
TEST(MesherSectionGeometry, KronrodStopsAtItsEvaluationBudget) {
  const auto slow = [](double x) { return std::sin(1e3 * x); };
  EXPECT_NEAR(integrate(slow, 0.0, 1.0, 1e-14, 0.0), (1.0 - std::cos(1e3)) / 1e3, 1e-13);
  const auto fast = [](double x) { return std::sin(1e7 * x); };
  EXPECT_THROW(integrate(fast, 0.0, 1.0, 1e-14, 0.0), sloshkit::mesher::UnresolvedGeometryError);
  EXPECT_THROW(integrate_smoothed(fast, 0.0, 1.0, 1e-14, 0.0),
               sloshkit::mesher::UnresolvedGeometryError);
}
