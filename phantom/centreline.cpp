#include "phantom/centreline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace phantom {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Two unit vectors perpendicular to the unit vector w and to each other.
void perpendicular(Vec3 w, Vec3& u, Vec3& v) {
  const Vec3 helper = std::abs(w.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  u = core::normalized(core::cross(w, helper));
  v = core::cross(w, u);
}

}  // namespace

Centreline helix(Vec3 centreLps, Vec3 axisLps, double radiusMm, double pitchMm, double turns) {
  const Vec3 w = core::normalized(axisLps);
  Vec3 u, v;
  perpendicular(w, u, v);
  Centreline c;
  c.at = [=](double t) {
    const double a = 2 * kPi * turns * t;
    return centreLps + (radiusMm * std::cos(a)) * u + (radiusMm * std::sin(a)) * v +
           (pitchMm * turns * (t - 0.5)) * w;
  };
  c.lengthMm = turns * std::hypot(2 * kPi * radiusMm, pitchMm);
  return c;
}

Centreline tortuous(Vec3 startLps, Vec3 endLps, double amplitude1Mm, double waves1, double amplitude2Mm,
                    double waves2) {
  const Vec3 axis = endLps - startLps;
  Vec3 u, v;
  perpendicular(core::normalized(axis), u, v);
  Centreline c;
  c.at = [=](double t) {
    return startLps + t * axis + (amplitude1Mm * std::sin(kPi * waves1 * t)) * u +
           (amplitude2Mm * std::sin(kPi * waves2 * t)) * v;
  };
  const int n = 100000;
  Vec3 prev = c.at(0);
  for (int i = 1; i <= n; ++i) {
    const Vec3 p = c.at(double(i) / n);
    c.lengthMm += core::norm(p - prev);
    prev = p;
  }
  return c;
}

Centreline polylineCentreline(std::vector<Vec3> vertices) {
  if (vertices.size() < 2) throw std::invalid_argument("a polyline centreline needs two vertices");
  std::vector<double> s{0};
  for (size_t i = 1; i < vertices.size(); ++i) s.push_back(s.back() + core::norm(vertices[i] - vertices[i - 1]));
  Centreline c;
  c.lengthMm = s.back();
  c.at = [vertices, s](double t) {
    const double target = std::min(std::max(t, 0.0), 1.0) * s.back();
    size_t i = 0;
    while (i + 2 < vertices.size() && s[i + 1] < target) ++i;
    const double f = (target - s[i]) / (s[i + 1] - s[i]);
    return vertices[i] + f * (vertices[i + 1] - vertices[i]);
  };
  return c;
}

void addTube(Phantom& phantom, const Centreline& centreline, double radiusMm, double value, const std::string& name,
             double t0, double t1, int segments) {
  for (int i = 0; i < segments; ++i) {
    const double a = t0 + (t1 - t0) * i / segments, b = t0 + (t1 - t0) * (i + 1) / segments;
    phantom.add(Capsule{centreline.at(a), centreline.at(b), radiusMm}, value, name);
  }
}

double distanceToCentreline(const Centreline& centreline, Vec3 pLps, double* tNearest) {
  const int n = 4000;
  int best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const double d = core::norm(centreline.at(double(i) / n) - pLps);
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  double lo = std::max(0, best - 1) / double(n), hi = std::min(n, best + 1) / double(n);
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  for (int it = 0; it < 60; ++it) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (core::norm(centreline.at(a) - pLps) < core::norm(centreline.at(b) - pLps))
      hi = b;
    else
      lo = a;
  }
  const double t = 0.5 * (lo + hi);
  const double d = core::norm(centreline.at(t) - pLps);
  if (tNearest) *tNearest = d < bestD ? t : double(best) / n;
  return std::min(d, bestD);
}

}  // namespace phantom
