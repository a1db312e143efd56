#include "reformat/cross_section.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reformat/curve_frames.h"
#include "reformat/volume_sampler.h"

namespace reformat {
namespace {

using picking::Vec3;

// Radial boundary distance along d from c: where the value first drops below level,
// interpolated between the samples either side; false when it never does within maxR.
bool boundary(const VolumeSampler& sample, Vec3 c, Vec3 d, double level, double step, double maxR, double& r) {
  double prevR = 0, prev = sample(c);
  for (double s = step; s <= maxR; s += step) {
    const double v = sample(c + s * d);
    if (!std::isfinite(v)) return false;
    if (v < level) {
      r = prevR + (prev - level) / (prev - v) * (s - prevR);
      return true;
    }
    prevR = s;
    prev = v;
  }
  return false;
}

LumenMeasure measure(const VolumeSampler& sample, const CrossSection& cs, const CrossSectionOptions& o) {
  LumenMeasure m;
  const double centre = sample(cs.pointLps);
  if (!std::isfinite(centre)) return m;
  const double radius = 0.5 * o.widthMm;
  std::vector<double> ring;
  for (int k = 0; k < 360; ++k) {
    const double a = 2 * std::acos(-1.0) * k / 360;
    const double v = sample(cs.pointLps + radius * (std::cos(a) * cs.normal + std::sin(a) * cs.binormal));
    if (std::isfinite(v)) ring.push_back(v);
  }
  if (ring.empty()) return m;
  std::nth_element(ring.begin(), ring.begin() + ring.size() / 2, ring.end());
  const double background = ring[ring.size() / 2];
  if (!(centre > background)) return m;  // the curve point is not in a bright lumen
  m.levelValue = 0.5 * (centre + background);
  const int n = std::max(8, o.directions / 2 * 2);
  std::vector<double> r(n);
  std::vector<Vec3> edge(n);
  const double step = 0.1 * sample.finestSpacingMm();
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::acos(-1.0) * k / n;
    const Vec3 d = std::cos(a) * cs.normal + std::sin(a) * cs.binormal;
    if (!boundary(sample, cs.pointLps, d, m.levelValue, step, radius, r[k])) return m;
    edge[k] = cs.pointLps + r[k] * d;
  }
  m.minDiameterMm = 1e300;
  for (int k = 0; k < n / 2; ++k) {
    const double d = r[k] + r[k + n / 2];
    m.minDiameterMm = std::min(m.minDiameterMm, d);
    m.maxDiameterMm = std::max(m.maxDiameterMm, d);
  }
  // Shoelace in the plane's (normal, binormal) coordinates; the centroid with it.
  double area2 = 0, cx = 0, cy = 0;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::acos(-1.0) * k / n, b = 2 * std::acos(-1.0) * (k + 1) / n;
    const double x0 = r[k] * std::cos(a), y0 = r[k] * std::sin(a);
    const double x1 = r[(k + 1) % n] * std::cos(b), y1 = r[(k + 1) % n] * std::sin(b);
    const double w = x0 * y1 - x1 * y0;
    area2 += w;
    cx += (x0 + x1) * w;
    cy += (y0 + y1) * w;
  }
  m.areaMm2 = 0.5 * area2;
  cx /= 3 * area2;
  cy /= 3 * area2;
  m.centroidLps = cs.pointLps + cx * cs.normal + cy * cs.binormal;
  m.offCentreMm = std::hypot(cx, cy);
  m.valid = true;
  return m;
}

}  // namespace

CrossSection crossSection(const picking::VolumeView& volume, const picking::Polyline& curve, double sMm,
                          const CrossSectionOptions& o) {
  if (!(o.widthMm > 0) || !std::isfinite(o.widthMm)) throw std::invalid_argument("the width must be positive");
  if (!(o.pixelMm > 0) || !std::isfinite(o.pixelMm)) throw std::invalid_argument("the pixel size must be positive");
  if (!std::isfinite(sMm)) throw std::invalid_argument("the position along the curve must be finite");
  const VolumeSampler sample(volume);
  // Frames 0.25 mm apart carry the rotation-minimizing normal to sMm as the CPR's do.
  const std::vector<CurveFrame> frames = curveFrames(curve, 0.25, o.rotationDeg);
  const double s = std::min(std::max(sMm, 0.0), frames.back().arcLengthMm);
  size_t k = 0;
  while (k + 1 < frames.size() && frames[k + 1].arcLengthMm <= s) ++k;
  CrossSection cs;
  const CurveFrame& f = frames[k];
  cs.arcLengthMm = s;
  cs.pointLps = f.pointLps + (s - f.arcLengthMm) * f.tangent;
  cs.tangent = f.tangent;
  cs.normal = f.normal;
  cs.binormal = f.binormal;
  const int half = static_cast<int>(std::floor(0.5 * o.widthMm / o.pixelMm));
  cs.image.width = cs.image.height = 2 * half + 1;
  if (double(cs.image.width) * cs.image.height > 64.0 * 1024 * 1024)
    throw std::invalid_argument("the image would be too large");
  cs.image.pixelXMm = cs.image.pixelYMm = o.pixelMm;
  cs.image.values.resize(static_cast<size_t>(cs.image.width) * cs.image.height);
  for (int y = 0; y < cs.image.height; ++y)
    for (int x = 0; x < cs.image.width; ++x)
      cs.image.values[static_cast<size_t>(y) * cs.image.width + x] = static_cast<float>(
          sample(cs.pointLps + ((x - half) * o.pixelMm) * cs.normal + ((y - half) * o.pixelMm) * cs.binormal));
  cs.lumen = measure(sample, cs, o);
  return cs;
}

}  // namespace reformat
