// Exact disk/rectangle/polygon intersections for tank cross-sections (see section_geometry.hpp).
// Angle differences use atan2 of the cross and dot products, which stays accurate when two nearly
// equal asin values would cancel.

#include "section_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace sloshkit::mesher::detail {
namespace {

constexpr double two_pi = 6.28318530717958647692;

double half_chord(double rho, double p) {
  return std::sqrt(std::max(0.0, (rho - p) * (rho + p)));
}

// Insertion sort for the few breakpoints of a section (std::sort on a small local array trips a
// GCC 12 -Warray-bounds false positive).
void sort_small(double* values, int count) {
  for (int i = 1; i < count; ++i) {
    const double value = values[i];
    int j = i - 1;
    for (; j >= 0 && values[j] > value; --j) {
      values[j + 1] = values[j];
    }
    values[j + 1] = value;
  }
}

} // namespace

AreaMoments rectangle_disk(const Rectangle& rect, double rho) {
  AreaMoments result;
  const double lo = std::max(rect.p0, -rho);
  const double hi = std::min(rect.p1, rho);
  if (!(rho > 0.0) || !(hi > lo) || !(rect.q1 > rect.q0)) {
    return result;
  }
  double breaks[6];
  int count = 0;
  breaks[count++] = lo;
  for (const double q : {rect.q0, rect.q1}) {
    if (std::abs(q) < rho) {
      const double p = half_chord(rho, q);
      for (const double candidate : {-p, p}) {
        if (candidate > lo && candidate < hi) {
          breaks[count++] = candidate;
        }
      }
    }
  }
  breaks[count++] = hi;
  sort_small(breaks, count);
  const double rho2 = rho * rho;
  for (int piece = 0; piece + 1 < count; ++piece) {
    const double u = breaks[piece];
    const double v = breaks[piece + 1];
    if (!(v > u)) {
      continue;
    }
    const double mid = 0.5 * (u + v);
    const double w_mid = half_chord(rho, mid);
    const bool upper_is_chord = w_mid < rect.q1;
    const bool lower_is_chord = -w_mid > rect.q0;
    const double upper_mid = upper_is_chord ? w_mid : rect.q1;
    const double lower_mid = lower_is_chord ? -w_mid : rect.q0;
    if (!(upper_mid > lower_mid)) {
      continue;
    }
    const double wu = half_chord(rho, u);
    const double wv = half_chord(rho, v);
    const double length = v - u;
    const double int_w =
        0.5 * (v * wv - u * wu) + 0.5 * rho2 * std::atan2(v * wu - u * wv, u * v + wu * wv);
    const double int_pw = -(wv * wv * wv - wu * wu * wu) / 3.0;
    const double int_w2 = rho2 * length - (v * v * v - u * u * u) / 3.0;
    const double int_p = 0.5 * (v * v - u * u);
    const double upper_area = upper_is_chord ? int_w : rect.q1 * length;
    const double lower_area = lower_is_chord ? -int_w : rect.q0 * length;
    const double upper_mp = upper_is_chord ? int_pw : rect.q1 * int_p;
    const double lower_mp = lower_is_chord ? -int_pw : rect.q0 * int_p;
    const double upper_sq = upper_is_chord ? int_w2 : rect.q1 * rect.q1 * length;
    const double lower_sq = lower_is_chord ? int_w2 : rect.q0 * rect.q0 * length;
    result.area += upper_area - lower_area;
    result.moment_p += upper_mp - lower_mp;
    result.moment_q += 0.5 * (upper_sq - lower_sq);
  }
  return result;
}

ArcMoments circle_in_rectangle(const Rectangle& rect, double rho) {
  // Crossings of the circle with the four edge lines, sorted by polar angle; each arc between
  // consecutive crossings is wholly inside or outside, decided at its midpoint. The cos/sin
  // integrals over an arc are differences of the crossing coordinates divided by rho, so only
  // atan2 is evaluated.
  ArcMoments result;
  if (!(rho > 0.0)) {
    return result;
  }
  struct Crossing {
    double angle, p, q;
  };
  Crossing crossings[9];
  int count = 0;
  const auto add = [&](double p, double q) {
    double angle = std::atan2(q, p);
    if (angle < 0.0) {
      angle += two_pi;
    }
    crossings[count++] = {angle, p, q};
  };
  for (const double p : {rect.p0, rect.p1}) {
    if (std::abs(p) < rho) {
      const double w = half_chord(rho, p);
      add(p, w);
      add(p, -w);
    }
  }
  for (const double q : {rect.q0, rect.q1}) {
    if (std::abs(q) < rho) {
      const double w = half_chord(rho, q);
      add(w, q);
      add(-w, q);
    }
  }
  const auto inside = [&](double p, double q) {
    return p >= rect.p0 && p <= rect.p1 && q >= rect.q0 && q <= rect.q1;
  };
  if (count == 0) {
    if (inside(rho, 0.0)) {
      result.angle = two_pi;
    }
    return result;
  }
  for (int i = 1; i < count; ++i) {
    const Crossing value = crossings[i];
    int j = i - 1;
    for (; j >= 0 && crossings[j].angle > value.angle; --j) {
      crossings[j + 1] = crossings[j];
    }
    crossings[j + 1] = value;
  }
  crossings[count] = crossings[0];
  crossings[count].angle += two_pi;
  for (int i = 0; i < count; ++i) {
    const Crossing& a = crossings[i];
    const Crossing& b = crossings[i + 1];
    const double delta = b.angle - a.angle;
    if (!(delta > 0.0)) {
      continue;
    }
    // Arc midpoint: along the bisector of the two crossings (flipped past a half turn).
    double mp = a.p + b.p;
    double mq = a.q + b.q;
    const double norm = std::sqrt(mp * mp + mq * mq);
    if (norm > 1e-6 * rho) {
      const double scale = (delta < 0.5 * two_pi ? rho : -rho) / norm;
      mp *= scale;
      mq *= scale;
    } else {
      const double middle = a.angle + 0.5 * delta;
      mp = rho * std::cos(middle);
      mq = rho * std::sin(middle);
    }
    if (!inside(mp, mq)) {
      continue;
    }
    result.angle += delta;
    result.integral_cos += (b.q - a.q) / rho;
    result.integral_sin += (a.p - b.p) / rho;
  }
  return result;
}

void rectangle_critical_radii(const Rectangle& rect, std::vector<double>& radii) {
  for (const double p : {rect.p0, rect.p1}) {
    for (const double q : {rect.q0, rect.q1}) {
      radii.push_back(std::sqrt(p * p + q * q));
    }
  }
  if (rect.q0 < 0.0 && rect.q1 > 0.0) {
    radii.push_back(std::abs(rect.p0));
    radii.push_back(std::abs(rect.p1));
  }
  if (rect.p0 < 0.0 && rect.p1 > 0.0) {
    radii.push_back(std::abs(rect.q0));
    radii.push_back(std::abs(rect.q1));
  }
}

double rectangle_min_distance(const Rectangle& rect) {
  const double p = std::clamp(0.0, rect.p0, rect.p1);
  const double q = std::clamp(0.0, rect.q0, rect.q1);
  return std::sqrt(p * p + q * q);
}

double rectangle_max_distance(const Rectangle& rect) {
  const double p = std::max(std::abs(rect.p0), std::abs(rect.p1));
  const double q = std::max(std::abs(rect.q0), std::abs(rect.q1));
  return std::sqrt(p * p + q * q);
}

double polygon_area(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

double polygon_disk_area(const std::vector<Eigen::Vector2d>& polygon, double rho) {
  if (polygon.size() < 3 || !(rho > 0.0)) {
    return 0.0;
  }
  const double rho2 = rho * rho;
  double total = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d a = polygon[i];
    const Eigen::Vector2d d = polygon[(i + 1) % polygon.size()] - a;
    double ts[4] = {0.0, 0.0, 0.0, 1.0};
    int count = 1;
    const double qa = d.squaredNorm();
    const double qb = 2.0 * a.dot(d);
    const double qc = a.squaredNorm() - rho2;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (qa > 0.0 && disc > 0.0) {
      const double root = std::sqrt(disc);
      for (const double t : {(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)}) {
        if (t > 0.0 && t < 1.0) {
          ts[count++] = t;
        }
      }
    }
    ts[count++] = 1.0;
    for (int k = 0; k + 1 < count; ++k) {
      const Eigen::Vector2d u = a + ts[k] * d;
      const Eigen::Vector2d v = a + ts[k + 1] * d;
      const double cross = u.x() * v.y() - u.y() * v.x();
      const Eigen::Vector2d mid = 0.5 * (u + v);
      if (mid.squaredNorm() < rho2) {
        total += 0.5 * cross;
      } else {
        total += 0.5 * rho2 * std::atan2(cross, u.dot(v));
      }
    }
  }
  return total;
}

} // namespace sloshkit::mesher::detail
