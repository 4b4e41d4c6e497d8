// An independent double-precision reference for a disk light's unoccluded irradiance factor:
// the integral of max(cos_i, 0) cos_l / r^2 dA over the part of the true disk above p's
// horizon, by quadrature (no closed form and no outline of scene/light). Polar coordinates
// around p's foot on the disk's plane: along each direction phi, Gauss-Legendre over the
// stretch of the ray inside the disk and above the horizon (both cut exactly), in
// rho = h tan(alpha), which resolves the integrand's peak of width h however close p is; over
// phi, adaptive Gauss-Legendre (bisection until two levels agree to 1e-13 of the total),
// started from the directions where the horizon line meets the rim and, for a foot outside
// the disk, the tangents: there the integrand of phi has its kinks.
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "scene/light.h"

namespace penumbra::test {

// Gauss-Legendre nodes and weights on [-1, 1].
inline void gaussLegendre(int k, std::vector<double>& x, std::vector<double>& w) {
  x.assign(k, 0.0);
  w.assign(k, 0.0);
  for (int i = 0; i < k; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (k + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p1 = 1.0, p2 = 0.0;
      for (int j = 0; j < k; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j + 1.0) * z * p2 - j * p3) / (j + 1.0);
      }
      dp = k * (z * p1 - p2) / (z * z - 1.0);
      const double z1 = z;
      z = z1 - p1 / dp;
      if (std::abs(z - z1) < 1e-15) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

inline double diskIrradianceIntegral(const scene::Light& disk, const glm::dvec3& p, const glm::dvec3& n) {
  // An orthonormal frame in double.
  const glm::dvec3 d = glm::normalize(glm::dvec3(disk.direction));
  const glm::dvec3 e1 = glm::normalize(glm::cross(d, glm::dvec3(disk.up))), e2 = glm::cross(e1, d);
  const glm::dvec3 c(disk.position);
  const double R = disk.radius, h = glm::dot(p - c, d);
  if (!(h > 0.0) || !(R > 0.0)) return 0.0;
  static std::vector<double> gx, gw;
  if (gx.empty()) gaussLegendre(24, gx, gw);
  // In the disk's plane, coordinates (x, y) along (e1, e2): p's foot, and the horizon
  // function s0 + a x + b y (>= 0: above p's horizon).
  const glm::dvec2 foot(glm::dot(p - c, e1), glm::dot(p - c, e2));
  const double s0 = glm::dot(n, c - p), a = glm::dot(n, e1), b = glm::dot(n, e2);
  const double lf = s0 + a * foot.x + b * foot.y, f2 = glm::dot(foot, foot);
  auto along = [&](double phi) {  // the integral along the ray from the foot at angle phi
    const glm::dvec2 u(std::cos(phi), std::sin(phi));
    const double fu = glm::dot(foot, u), disc = fu * fu - f2 + R * R;
    if (!(disc > 0.0)) return 0.0;
    double lo = std::max(0.0, -fu - std::sqrt(disc)), hi = -fu + std::sqrt(disc);
    const double slope = a * u.x + b * u.y;
    if (slope > 0.0) lo = std::max(lo, -lf / slope);
    else if (slope < 0.0) hi = std::min(hi, -lf / slope);
    else if (lf < 0.0) return 0.0;
    if (!(hi > lo)) return 0.0;
    const double a0 = std::atan(lo / h), a1 = std::atan(hi / h);
    double sum = 0.0;
    for (size_t j = 0; j < gx.size(); ++j) {
      const double al = 0.5 * (a0 + a1) + 0.5 * (a1 - a0) * gx[j], t = std::tan(al);
      const double rho = h * t, jac = h * (1.0 + t * t);
      const glm::dvec2 q = foot + rho * u;
      const glm::dvec3 v = c + q.x * e1 + q.y * e2 - p;
      const double r2 = glm::dot(v, v);
      sum += gw[j] * std::max(glm::dot(n, v), 0.0) * h / (r2 * r2) * rho * jac;
    }
    return 0.5 * (a1 - a0) * sum;
  };
  auto gauss = [&](double p0, double p1) {
    double s = 0.0;
    for (size_t i = 0; i < gx.size(); ++i) s += gw[i] * along(0.5 * (p0 + p1) + 0.5 * (p1 - p0) * gx[i]);
    return 0.5 * (p1 - p0) * s;
  };
  // Break points: where the horizon line meets the rim, and the tangents from an outside foot.
  const double centre = std::atan2(-foot.y, -foot.x);
  std::vector<double> cuts;
  const double kappa = std::hypot(a, b);
  if (kappa > 0.0) {
    const glm::dvec2 ax(a / kappa, b / kappa), ay(-ax.y, ax.x);
    const double t0 = -s0 / kappa;  // the horizon line: s = t0 along ax
    if (std::abs(t0) < R)
      for (double sgn : {-1.0, 1.0}) {
        const glm::dvec2 q = t0 * ax + sgn * std::sqrt(R * R - t0 * t0) * ay - foot;
        cuts.push_back(std::atan2(q.y, q.x));
      }
  }
  double p0 = centre - M_PI, p1 = centre + M_PI;
  if (f2 > R * R) {  // the disk seen from outside: within its tangents
    const double half = std::asin(R / std::sqrt(f2));
    p0 = centre - half;
    p1 = centre + half;
  }
  std::vector<double> breaks = {p0, p1};
  for (double cut : cuts) {
    while (cut < p0) cut += 2.0 * M_PI;
    while (cut > p0 + 2.0 * M_PI) cut -= 2.0 * M_PI;
    if (cut > p0 && cut < p1) breaks.push_back(cut);
  }
  std::sort(breaks.begin(), breaks.end());
  double total = 0.0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) total += gauss(breaks[i], breaks[i + 1]);
  const double tol = 1e-13 * std::max(std::abs(total), 1e-300);
  std::function<double(double, double, double, int)> adapt = [&](double q0, double q1, double whole, int depth) {
    const double m = 0.5 * (q0 + q1), l = gauss(q0, m), r = gauss(m, q1);
    if (depth >= 40 || std::abs(l + r - whole) <= tol) return l + r;
    return adapt(q0, m, l, depth + 1) + adapt(m, q1, r, depth + 1);
  };
  double sum = 0.0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) sum += adapt(breaks[i], breaks[i + 1], gauss(breaks[i], breaks[i + 1]), 0);
  return sum;
}

}  // namespace penumbra::test
