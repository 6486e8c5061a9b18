// Tank geometry against docs/benchmarks.md section 6 (ASME F&D head, SPICEsat tank) and the
// cross-check values for other heads; signed distance and bad-input messages.

#include "sloshkit/mesher/tank.hpp"

#include "support/expect_relative.hpp"
#include "support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace sloshkit::mesher;
using sloshkit::test_support::expect_relative;
using sloshkit::test_support::thrown_message;

namespace {

constexpr double mm = 1e-3;
constexpr double pi = 3.14159265358979323846;

TankSpec spicesat_spec() {
  TankSpec spec;
  spec.inside_diameter = 90 * mm;
  spec.straight_length = 129.5 * mm;
  spec.lower_head = asme_flanged_and_dished_head();
  spec.upper_head = asme_flanged_and_dished_head();
  spec.axis = TankAxis::x;
  return spec;
}

std::string message_of(const TankSpec& spec) {
  return thrown_message<std::invalid_argument>([&] { const Tank tank(spec); });
}

} // namespace

TEST(MesherTank, SpicesatHeadAndVolumeMatchValidation) {
  const Tank tank(spicesat_spec());
  const HeadGeometry& head = tank.head(TankEnd::lower);
  // docs/benchmarks.md section 6 quotes 6-9 digits; tolerance = half a unit of the last quoted
  // digit.
  expect_relative("head depth [mm]", head.depth / mm, 15.240385, 0.5e-6 / 15.24);
  expect_relative("tangency height z_t [mm]", head.knuckle_height / mm, 4.771890, 0.5e-6 / 4.77);
  expect_relative("tangency radius rho_t [mm]", head.knuckle_crown_radius / mm, 42.127660,
                  0.5e-6 / 42.1);
  expect_relative("V_head [mm^3]", head.volume / (mm * mm * mm), 59048.274, 0.5e-3 / 59048.0);
  expect_relative("cylinder [mm^3]", tank.cylinder_volume() / (mm * mm * mm), 823843.403,
                  0.5e-3 / 823843.0);
  expect_relative("tank volume [mm^3]", tank.volume() / (mm * mm * mm), 941939.952, 1e-9);
  expect_relative("overall length [mm]", tank.overall_length() / mm, 159.98077, 1e-7);
}

TEST(MesherTank, OtherHeadsMatchValidationCrossChecks) {
  struct Case {
    const char* name;
    HeadSpec head;
    double depth_mm;
    double volume_d3;
  };
  const Case cases[] = {
      {"10% torispherical", ten_percent_torispherical_head(), 17.4397, 0.098966},
      {"Korbbogen", korbbogen_head(), 22.9025, 0.130772},
      {"L=0.9D r=0.17D", torispherical_head(0.9, 0.17), 22.3962, 0.132841},
      {"hemisphere", hemispherical_head(), 45.0, pi / 12.0},
      {"2:1 ellipsoidal", ellipsoidal_2_to_1_head(), 22.5, pi / 24.0},
      {"flat", flat_head(), 0.0, 0.0},
  };
  for (const Case& c : cases) {
    TankSpec spec = spicesat_spec();
    spec.lower_head = c.head;
    spec.upper_head = c.head;
    const Tank tank(spec);
    const double d3 = std::pow(90 * mm, 3);
    std::printf("%s: depth measured %.7f mm expected %.4f mm; V/D^3 measured %.7f expected %.6f\n",
                c.name, tank.head_depth(TankEnd::lower) / mm, c.depth_mm,
                tank.head_volume(TankEnd::lower) / d3, c.volume_d3);
    EXPECT_NEAR(tank.head_depth(TankEnd::lower) / mm, c.depth_mm, 0.5e-4) << c.name;
    EXPECT_NEAR(tank.head_volume(TankEnd::lower) / d3, c.volume_d3, 0.5e-6) << c.name;
  }
}

TEST(MesherTank, ClosedFormHeadVolumeMatchesProfileIntegral) {
  // Independent check of the knuckle/crown closed form: Simpson on pi rho(z)^2 per smooth piece.
  const Tank tank(spicesat_spec());
  const HeadGeometry& head = tank.head(TankEnd::upper);
  const auto simpson = [&](double a, double b) {
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double z = a + (b - a) * i / n;
      const double rho = head_radius_at_height(head, tank.radius(), z);
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      sum += w * pi * rho * rho;
    }
    return sum * (b - a) / (3.0 * n);
  };
  const double integral =
      simpson(0.0, head.knuckle_height) + simpson(head.knuckle_height, head.depth);
  expect_relative("V_head closed form vs Simpson", head.volume, integral, 1e-12);
  // volume_below_axial is continuous and ends at the tank volume.
  EXPECT_NEAR(tank.volume_below_axial(tank.upper_end()), tank.volume(), 1e-18);
  EXPECT_NEAR(tank.volume_below_axial(0.0), 0.5 * tank.volume(), 1e-18);
}

TEST(MesherTank, SphereVolume) {
  const Tank sphere(sphere_tank_spec(0.2, Eigen::Vector3d(1.0, 2.0, 3.0)));
  expect_relative("sphere volume", sphere.volume(), pi / 6.0 * 0.008, 1e-14);
  EXPECT_NEAR(sphere.signed_distance(Eigen::Vector3d(1.0, 2.0, 3.0)), -0.1, 1e-15);
  EXPECT_NEAR(sphere.signed_distance(Eigen::Vector3d(1.3, 2.0, 3.0)), 0.2, 1e-15);
  EXPECT_NEAR(sphere.signed_distance(Eigen::Vector3d(1.0, 2.05, 3.0)), -0.05, 1e-15);
}

TEST(MesherTank, SignedDistanceOfSpicesat) {
  TankSpec spec = spicesat_spec();
  spec.axis = TankAxis::z;
  spec.centre = Eigen::Vector3d(0.15, 0.0, 0.0);
  const Tank tank(spec);
  const Eigen::Vector3d c = spec.centre;
  // Cylinder wall, apex and knuckle points; sign negative inside.
  EXPECT_NEAR(tank.signed_distance(c + Eigen::Vector3d(0.04, 0.0, 0.01)), -0.005, 1e-15);
  EXPECT_NEAR(tank.signed_distance(c + Eigen::Vector3d(0.0, 0.05, -0.02)), 0.005, 1e-15);
  EXPECT_NEAR(tank.signed_distance(c + Eigen::Vector3d(0.0, 0.0, tank.upper_end() + 0.001)), 0.001,
              1e-15);
  EXPECT_NEAR(tank.signed_distance(c + Eigen::Vector3d(0.0, 0.0, tank.upper_end() - 0.001)), -0.001,
              1e-15);
  // A point on the outward normal of the knuckle at 30 degrees, 1 mm outside.
  const HeadGeometry& head = tank.head(TankEnd::upper);
  const double angle = pi / 6.0;
  const double rho = head.knuckle_centre_radius + (head.knuckle_radius + 0.001) * std::cos(angle);
  const double z = 0.5 * spec.straight_length + (head.knuckle_radius + 0.001) * std::sin(angle);
  EXPECT_NEAR(tank.signed_distance(c + Eigen::Vector3d(rho, 0.0, z)), 0.001, 1e-15);
  EXPECT_TRUE(tank.contains(c));
  EXPECT_FALSE(tank.contains(c + Eigen::Vector3d(0.0, 0.0, 0.081)));
  // Profile radius is continuous at the tangent line and the knuckle-crown junction.
  const double half = 0.5 * spec.straight_length;
  EXPECT_NEAR(tank.profile_radius(half + 1e-12), tank.radius(), 1e-9);
  EXPECT_NEAR(tank.profile_radius(half + head.knuckle_height + 1e-12),
              tank.profile_radius(half + head.knuckle_height - 1e-12), 1e-9);
}

TEST(MesherTank, EllipsoidalSignedDistance) {
  TankSpec spec = spicesat_spec();
  spec.upper_head = ellipsoidal_2_to_1_head();
  const Tank tank(spec);
  // Apex of the ellipsoid on the axis, and a point inside near the tangent plane (nearest wall: the
  // cylinder).
  EXPECT_NEAR(tank.signed_distance(Eigen::Vector3d(tank.upper_end() - 0.002, 0.0, 0.0)), -0.002,
              1e-14);
  EXPECT_NEAR(tank.signed_distance(Eigen::Vector3d(0.5 * spec.straight_length, 0.0, 0.044)), -0.001,
              1e-14);
}

TEST(MesherTank, RejectsBadInputWithClearMessages) {
  TankSpec spec = spicesat_spec();
  spec.inside_diameter = 0.0;
  EXPECT_NE(message_of(spec).find("inside_diameter"), std::string::npos);
  spec = spicesat_spec();
  spec.straight_length = -0.01;
  EXPECT_NE(message_of(spec).find("straight_length"), std::string::npos);
  spec = spicesat_spec();
  spec.lower_head = torispherical_head(0.4, 0.45);
  EXPECT_NE(message_of(spec).find("smaller than the dish radius"), std::string::npos)
      << message_of(spec);
  spec = spicesat_spec();
  spec.upper_head = torispherical_head(0.45, 0.1);
  EXPECT_NE(message_of(spec).find("deeper than the tank radius"), std::string::npos);
  spec = spicesat_spec();
  spec.upper_head.kind = HeadKind::ellipsoidal;
  spec.upper_head.depth_factor = 0.6;
  EXPECT_NE(message_of(spec).find("deeper than the tank radius"), std::string::npos);
  spec = spicesat_spec();
  spec.upper_head = torispherical_head(1.0, 0.0);
  EXPECT_NE(message_of(spec).find("positive"), std::string::npos);
  spec = spicesat_spec();
  spec.straight_length = 0.0;
  spec.lower_head = flat_head();
  spec.upper_head = flat_head();
  EXPECT_NE(message_of(spec).find("no volume"), std::string::npos);
  spec = spicesat_spec();
  spec.inside_diameter = std::nan("");
  EXPECT_NE(message_of(spec).find("inside_diameter"), std::string::npos);
  std::printf("example message: %s\n", message_of(spec).c_str());
}
