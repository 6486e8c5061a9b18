// Volume under a plane in the unit cube and its inverse, after Scardovelli & Zaleski 2000
// (JCP 164:228, "Analytical relations connecting linear interfaces and volume fractions in
// rectangular grids", eqs. 20-24 and sec. 3).
//
// With the normal folded into the first octant and scaled so that m1 + m2 + m3 = 1, sorted
// m1 <= m2 <= m3, the liquid volume V(a) below m . xi = a is, for 0 <= a <= 1/2,
//   a^3 / (6 m1 m2 m3)                                             a < m1
//   P(a) = (3 a^2 - 3 a m1 + m1^2) / (6 m2 m3)                      m1 <= a < m2
//   P(a) - (a - m2)^3 / (6 m1 m2 m3)                                m2 <= a < min(m1 + m2, m3)
//   (a - (m1 + m2)/2) / m3                                           m1 + m2 <= a (if m1 + m2 <=
//   m3) P(a) - [(a - m2)^3 + (a - m3)^3] / (6 m1 m2 m3)                  m3 <= a (if m3 < m1 + m2)
// and V(1 - a) = 1 - V(a). These are the inclusion-exclusion terms of the paper regrouped so that
// no term divides by a vanishing m1 outside its (then empty) range: (a - m2)^3 / m1 is evaluated as
// t^2 (t/m1) with 0 <= t < m1. The inverse uses the paper's closed forms (cube root, quadratic, and
// the trigonometric root of the cubic) and one or two safeguarded Newton steps on V(a) - V, which
// remove the loss of accuracy of the cubic formula for nearly two-dimensional normals.

#include "sloshkit/vof_solver/plic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sloshkit::vof {
namespace {

constexpr double pi = 3.14159265358979323846;

/// Normal folded into the first octant and L1-normalised, sorted ascending, and the plane constant
/// mapped to match.
struct CanonicalPlane {
  double m1 = 0.0, m2 = 0.0, m3 = 1.0;
  double scale = 1.0;  ///< |n|_1
  double offset = 0.0; ///< sum of the negative components of n
};

CanonicalPlane canonical(const Eigen::Vector3d& normal) {
  CanonicalPlane p;
  std::array<double, 3> m{};
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(normal[i])) {
      throw std::invalid_argument("plic: the plane normal must be finite");
    }
    m[static_cast<std::size_t>(i)] = std::abs(normal[i]);
    if (normal[i] < 0.0) {
      p.offset += normal[i];
    }
  }
  p.scale = m[0] + m[1] + m[2];
  if (!(p.scale > 0.0)) {
    throw std::invalid_argument("plic: the plane normal must not be zero");
  }
  std::sort(m.begin(), m.end());
  p.m1 = m[0] / p.scale;
  p.m2 = m[1] / p.scale;
  p.m3 = m[2] / p.scale;
  return p;
}

/// V(a) and dV/da for 0 <= a <= 1/2 (the lower half; see the file comment).
struct VolumeAndArea {
  double volume;
  double area;
};

VolumeAndArea lower_half_volume(const CanonicalPlane& p, double a) {
  const double m1 = p.m1, m2 = p.m2, m3 = p.m3;
  if (a < m1) {
    const double d = 6.0 * m1 * m2 * m3;
    return {a * a * a / d, 3.0 * a * a / d};
  }
  if (a < m2) {
    const double d = 6.0 * m2 * m3;
    return {(3.0 * a * a - 3.0 * a * m1 + m1 * m1) / d, (6.0 * a - 3.0 * m1) / d};
  }
  if (m1 + m2 <= m3 && a >= m1 + m2) {
    return {(a - 0.5 * (m1 + m2)) / m3, 1.0 / m3};
  }
  const double d = 6.0 * m2 * m3;
  double volume = (3.0 * a * a - 3.0 * a * m1 + m1 * m1) / d;
  double area = (6.0 * a - 3.0 * m1) / d;
  const double t2 = a - m2; // 0 <= t2 < m1 here, so m1 > 0
  const double r2 = t2 / m1;
  volume -= t2 * t2 * r2 / d;
  area -= 3.0 * t2 * r2 / d;
  if (a >= m3) {
    const double t3 = a - m3;
    const double r3 = t3 / m1;
    volume -= t3 * t3 * r3 / d;
    area -= 3.0 * t3 * r3 / d;
  }
  return {volume, area};
}

double canonical_volume(const CanonicalPlane& p, double a) {
  if (a <= 0.0) {
    return 0.0;
  }
  if (a >= 1.0) {
    return 1.0;
  }
  if (a <= 0.5) {
    return std::clamp(lower_half_volume(p, a).volume, 0.0, 1.0);
  }
  return std::clamp(1.0 - lower_half_volume(p, 1.0 - a).volume, 0.0, 1.0);
}

/// The real root in [lo, hi] of a^3 + b a^2 + c a + d = 0 (trigonometric form; three real roots
/// or one), the closest one if round-off moved it out of the bracket.
double cubic_root_in(double b, double c, double d, double lo, double hi) {
  const double p = c - b * b / 3.0;
  const double q = 2.0 * b * b * b / 27.0 - b * c / 3.0 + d;
  const double shift = -b / 3.0;
  std::array<double, 3> roots{};
  int count = 0;
  const double disc = q * q / 4.0 + p * p * p / 27.0;
  if (p < 0.0 && disc <= 0.0) {
    const double r = 2.0 * std::sqrt(-p / 3.0);
    const double arg = std::clamp(3.0 * q / (p * r), -1.0, 1.0);
    const double phi = std::acos(arg) / 3.0;
    for (int k = 0; k < 3; ++k) {
      roots[static_cast<std::size_t>(count++)] = r * std::cos(phi - 2.0 * pi * k / 3.0) + shift;
    }
  } else {
    const double s = std::sqrt(std::max(disc, 0.0));
    roots[static_cast<std::size_t>(count++)] =
        std::cbrt(-q / 2.0 + s) + std::cbrt(-q / 2.0 - s) + shift;
  }
  double best = 0.5 * (lo + hi);
  double best_distance = INFINITY;
  for (int k = 0; k < count; ++k) {
    const double root = roots[static_cast<std::size_t>(k)];
    const double distance = root < lo ? lo - root : (root > hi ? root - hi : 0.0);
    if (distance < best_distance) {
      best_distance = distance;
      best = root;
    }
  }
  return std::clamp(best, lo, hi);
}

/// a in [0, 1/2] with lower_half_volume(a) = v, v in [0, V(1/2)].
double lower_half_alpha(const CanonicalPlane& p, double v) {
  const double m1 = p.m1, m2 = p.m2, m3 = p.m3;
  const double v1 = m2 > 0.0 ? m1 * m1 / (6.0 * m2 * m3) : 0.0;
  double a = 0.0, lo = 0.0, hi = 0.5;
  if (v < v1) {
    a = std::cbrt(6.0 * m1 * m2 * m3 * v);
    hi = m1;
  } else {
    const double v2 = lower_half_volume(p, std::min(m2, 0.5)).volume;
    if (v < v2) {
      a = 0.5 * m1 + std::sqrt(std::max(2.0 * m2 * m3 * v - m1 * m1 / 12.0, 0.0));
      lo = m1;
      hi = m2;
    } else if (m1 + m2 <= m3) {
      const double v12 = 0.5 * (m1 + m2) / m3;
      if (v < v12) {
        // a^3 - 3 (m1 + m2) a^2 + 3 (m1^2 + m2^2) a - (m1^3 + m2^3) + 6 m1 m2 m3 V = 0
        lo = m2;
        hi = m1 + m2;
        a = cubic_root_in(-3.0 * (m1 + m2), 3.0 * (m1 * m1 + m2 * m2),
                          6.0 * m1 * m2 * m3 * v - (m1 * m1 * m1 + m2 * m2 * m2), lo, hi);
      } else {
        a = m3 * v + 0.5 * (m1 + m2);
        lo = m1 + m2;
      }
    } else {
      const double v3 = lower_half_volume(p, m3).volume;
      if (v < v3) {
        lo = m2;
        hi = m3;
        a = cubic_root_in(-3.0 * (m1 + m2), 3.0 * (m1 * m1 + m2 * m2),
                          6.0 * m1 * m2 * m3 * v - (m1 * m1 * m1 + m2 * m2 * m2), lo, hi);
      } else {
        // 2 a^3 - 3 a^2 + 3 S2 a - S3 + 6 m1 m2 m3 V = 0, S_k = m1^k + m2^k + m3^k
        lo = m3;
        const double s2 = m1 * m1 + m2 * m2 + m3 * m3;
        const double s3 = m1 * m1 * m1 + m2 * m2 * m2 + m3 * m3 * m3;
        a = cubic_root_in(-1.5, 1.5 * s2, 0.5 * (6.0 * m1 * m2 * m3 * v - s3), lo, hi);
      }
    }
  }
  // Newton polish on the robust V(a), kept inside the case's bracket.
  for (int iteration = 0; iteration < 3; ++iteration) {
    const VolumeAndArea va = lower_half_volume(p, a);
    if (!(va.area > 0.0)) {
      break;
    }
    const double next = std::clamp(a - (va.volume - v) / va.area, lo, hi);
    const double change = std::abs(next - a);
    a = next;
    if (change <= 1e-16) {
      break;
    }
  }
  return a;
}

} // namespace

double plane_volume(const Eigen::Vector3d& normal, double alpha) {
  const CanonicalPlane p = canonical(normal);
  return canonical_volume(p, (alpha - p.offset) / p.scale);
}

double plane_alpha(const Eigen::Vector3d& normal, double volume_fraction) {
  const CanonicalPlane p = canonical(normal);
  const double v = std::clamp(volume_fraction, 0.0, 1.0);
  double a = 0.0;
  if (v <= 0.5) {
    a = lower_half_alpha(p, v);
  } else {
    a = 1.0 - lower_half_alpha(p, 1.0 - v);
  }
  return a * p.scale + p.offset;
}

double box_liquid_fraction(const InterfacePlane& plane, const Eigen::Vector3d& lower,
                           const Eigen::Vector3d& size) {
  // n . (lower + size o eta) <= alpha  <=>  (n o size) . eta <= alpha - n . lower, eta in [0,1]^3
  const Eigen::Vector3d scaled = plane.normal.cwiseProduct(size);
  return plane_volume(scaled, plane.alpha - plane.normal.dot(lower));
}

} // namespace sloshkit::vof
