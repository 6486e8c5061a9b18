// PLIC geometry (unit tests): the Scardovelli-Zaleski volume/plane-constant pair, plane
// reconstruction and polygons, checked against closed forms and the identity
// dV/dalpha = polygon area / |n|_2. Brute-force and sphere checks: plic_accuracy_test.cpp.

#include "sloshkit/vof_solver/plic.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace {

using sloshkit::vof::InterfacePlane;
using sloshkit::vof::plane_alpha;
using sloshkit::vof::plane_volume;

TEST(PlicPlane, ClosedFormsForSimpleNormals) {
  // Axis normal: V = alpha; diagonal normal (1,1,1)/3 below the first vertex: V = (3a)^3 / 6.
  EXPECT_NEAR(plane_volume(Eigen::Vector3d(0, 0, 1), 0.3), 0.3, 1e-15);
  EXPECT_NEAR(plane_volume(Eigen::Vector3d(0, 0, -1), -0.3), 0.7, 1e-15);
  EXPECT_NEAR(plane_volume(Eigen::Vector3d(1, 1, 1) / 3.0, 0.1), std::pow(0.3, 3) / 6.0, 1e-15);
  EXPECT_NEAR(plane_volume(Eigen::Vector3d(1, 1, 1), 1.5), 0.5, 1e-15);
  EXPECT_NEAR(plane_volume(Eigen::Vector3d(1, 1, 0), 1.0), 0.5, 1e-15);
}

TEST(PlicPlane, AlphaInvertsVolumeToRoundOffIncludingDegenerateNormalsAndExtremeFractions) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> component(-1.0, 1.0);
  const double fractions[] = {0.0, 1e-300, 1e-15, 1e-9, 1e-4, 0.01,     0.1,       0.3, 0.49,
                              0.5, 0.51,   0.7,   0.9,  0.99, 1 - 1e-9, 1 - 1e-15, 1.0};
  double worst = 0.0;
  double worst_relative_small = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    Eigen::Vector3d n(component(rng), component(rng), component(rng));
    if (trial % 2 == 0) {
      n = n.cwiseAbs();
    }
    if (trial % 5 == 1) {
      n[trial % 3] = 0.0;
    } else if (trial % 5 == 2) {
      n[trial % 3] = 1e-12 * component(rng); // nearly two-dimensional
    } else if (trial % 5 == 3) {
      n[trial % 3] = 0.0;
      n[(trial + 1) % 3] = 1e-9 * component(rng); // nearly axis aligned
    }
    for (const double v : fractions) {
      const double alpha = plane_alpha(n, v);
      ASSERT_TRUE(std::isfinite(alpha));
      const double back = plane_volume(n, alpha);
      worst = std::max(worst, std::abs(back - v));
      // Relative accuracy at tiny V is only representable when the liquid corner is the origin
      // (alpha is stored relative to it), i.e. for a normal with no negative component.
      if (v > 1e-200 && v < 1e-3 && n.minCoeff() >= 0.0) { // a^3 of 1e-300 is subnormal
        worst_relative_small = std::max(worst_relative_small, std::abs(back - v) / v);
      }
    }
  }
  std::cout << "V(alpha(V)) - V: measured max abs error " << worst
            << ", tolerance 1e-15; relative error for V < 1e-3: measured " << worst_relative_small
            << ", tolerance 1e-12\n";
  EXPECT_LT(worst, 1e-15);
  EXPECT_LT(worst_relative_small, 1e-12);
}

TEST(PlicPlane, BoxFractionIsTheVolumeOfTheSubBox) {
  const InterfacePlane plane{Eigen::Vector3d(0.2, -0.5, 0.3), 0.1};
  // Splitting the cube along x into two boxes must add up to the whole.
  const double whole = plane_volume(plane.normal, plane.alpha);
  const double left = sloshkit::vof::box_liquid_fraction(plane, Eigen::Vector3d::Zero(),
                                                         Eigen::Vector3d(0.3, 1, 1));
  const double right = sloshkit::vof::box_liquid_fraction(plane, Eigen::Vector3d(0.3, 0, 0),
                                                          Eigen::Vector3d(0.7, 1, 1));
  EXPECT_NEAR(0.3 * left + 0.7 * right, whole, 1e-15);
}

TEST(PlicPlane, PolygonAreaIsTheDerivativeOfTheVolume) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> component(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d n(component(rng), component(rng), component(rng));
    const double v = 0.05 + 0.9 * (trial + 0.5) / 100.0;
    const InterfacePlane plane{n, plane_alpha(n, v)};
    const std::vector<Eigen::Vector3d> polygon = sloshkit::vof::plane_polygon(plane);
    ASSERT_GE(polygon.size(), 3u);
    double area = 0.0;
    for (std::size_t t = 1; t + 1 < polygon.size(); ++t) {
      const Eigen::Vector3d cross = (polygon[t] - polygon[0]).cross(polygon[t + 1] - polygon[0]);
      EXPECT_GT(cross.dot(n), 0.0) << "polygon must be counter-clockwise seen from the gas side";
      area += 0.5 * cross.norm();
    }
    for (const Eigen::Vector3d& p : polygon) {
      EXPECT_NEAR(n.dot(p), plane.alpha, 1e-14);
    }
    const double step = 1e-6;
    const double derivative =
        (plane_volume(n, plane.alpha + step) - plane_volume(n, plane.alpha - step)) / (2 * step);
    worst = std::max(worst, std::abs(derivative * n.norm() - area));
  }
  std::cout << "polygon area vs n dV/dalpha: measured max error " << worst << ", tolerance 1e-8\n";
  EXPECT_LT(worst, 1e-8);
}

// Volume fractions of the half space n . (x - p) <= 0 on a 3x3x3 block, exactly.
sloshkit::vof::Stencil27 plane_stencil(const Eigen::Vector3d& n, const Eigen::Vector3d& p) {
  sloshkit::vof::Stencil27 s{};
  for (int e = -1; e <= 1; ++e) {
    for (int b = -1; b <= 1; ++b) {
      for (int a = -1; a <= 1; ++a) {
        // cell (a,b,e) spans [a - 1/2, a + 1/2]^3 around the block centre 0
        const Eigen::Vector3d lower(a - 0.5, b - 0.5, e - 0.5);
        s[static_cast<std::size_t>((a + 1) + 3 * (b + 1) + 9 * (e + 1))] =
            plane_volume(n, n.dot(p) - n.dot(lower));
      }
    }
  }
  return s;
}

// The heights along the axis of the largest |n| are exact (each column's sum is the plane's mean
// height over the column, which for a plane is its height at the column centre, so the centred
// difference is exact) when the plane n . (x - p) = 0 stays inside every column of the 3x3x3 block
// (|height| < 3/2 at the four corners of the column's cross-section).
bool heights_are_exact(const Eigen::Vector3d& n, const Eigen::Vector3d& p) {
  int axis = 0;
  n.cwiseAbs().maxCoeff(&axis);
  const int t1 = (axis + 1) % 3, t2 = (axis + 2) % 3;
  for (const double x1 : {-1.5, -0.5, 0.5, 1.5}) {
    for (const double x2 : {-1.5, -0.5, 0.5, 1.5}) {
      const double height = p[axis] - (n[t1] * (x1 - p[t1]) + n[t2] * (x2 - p[t2])) / n[axis];
      if (std::abs(height) >= 1.5) {
        return false;
      }
    }
  }
  return true;
}

TEST(PlicPlane, MixedYoungsCentredIsExactForPlanesAndBeatsYoungs) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> component(-1.0, 1.0);
  std::uniform_real_distribution<double> shift(-0.3, 0.3);
  double myc_worst = 0.0, youngs_sum = 0.0, myc_sum = 0.0;
  int count = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::Vector3d n(component(rng), component(rng), component(rng));
    n /= n.lpNorm<1>();
    const sloshkit::vof::Stencil27 s =
        plane_stencil(n, Eigen::Vector3d(shift(rng), shift(rng), shift(rng)));
    if (s[13] < 1e-6 || s[13] > 1 - 1e-6) {
      continue;
    }
    const Eigen::Vector3d myc = sloshkit::vof::mixed_youngs_centred_normal(s).normalized();
    const Eigen::Vector3d youngs = sloshkit::vof::youngs_normal(s).normalized();
    const double myc_error = std::acos(std::min(1.0, myc.dot(n.normalized())));
    const double youngs_error = std::acos(std::min(1.0, youngs.dot(n.normalized())));
    myc_worst = std::max(myc_worst, myc_error);
    myc_sum += myc_error;
    youngs_sum += youngs_error;
    ++count;
  }
  std::cout << "normal angle error for planes over " << count << " cells: MYC mean "
            << myc_sum / count << " rad (max " << myc_worst << "), Youngs mean "
            << youngs_sum / count << " rad; tolerance: MYC mean < Youngs mean / 5\n";
  EXPECT_LT(myc_sum, 0.2 * youngs_sum);
}

// Where the heights are exact the centred candidate is the plane's normal, and MYC must return it
// to round-off (Aulisa et al. 2007: the centred scheme reconstructs planes exactly when the
// columns hold the whole transition). Planes n = (a, b, 1) up to axis order and signs, |a|, |b|
// <= 0.4, through a point p with |p_i| <= 0.1: over the block (|x_i - p_i| <= 1.6) the plane
// stays within 0.1 + 2 x 0.4 x 1.6 = 1.38 < 1.5 of the centre, so every plane qualifies (checked).
TEST(PlicPlane, MixedYoungsCentredIsExactWhereTheHeightsAreExact) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> slope(-0.4, 0.4);
  std::uniform_real_distribution<double> shift(-0.1, 0.1);
  std::uniform_int_distribution<int> pick(0, 5);
  double worst = 0.0;
  int exact_heights = 0, planes = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const int axis = pick(rng) % 3;
    Eigen::Vector3d n;
    n[axis] = pick(rng) % 2 == 0 ? 1.0 : -1.0;
    n[(axis + 1) % 3] = slope(rng);
    n[(axis + 2) % 3] = slope(rng);
    n /= n.lpNorm<1>();
    const Eigen::Vector3d point(shift(rng), shift(rng), shift(rng));
    const sloshkit::vof::Stencil27 s = plane_stencil(n, point);
    if (s[13] < 1e-6 || s[13] > 1 - 1e-6) {
      continue;
    }
    ++planes;
    exact_heights += heights_are_exact(n, point) ? 1 : 0;
    const Eigen::Vector3d myc = sloshkit::vof::mixed_youngs_centred_normal(s);
    worst = std::max(worst, (myc - n).lpNorm<1>());
  }
  std::cout << planes << " planes, " << exact_heights
            << " with exact heights; MYC normal (unit L1) error measured max " << worst
            << ", tolerance 1e-12 (round-off)\n";
  EXPECT_EQ(exact_heights, planes);
  EXPECT_GE(planes, 400);
  EXPECT_LT(worst, 1e-12);
}

} // namespace
