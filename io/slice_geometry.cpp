#include "io/slice_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace io::detail {
namespace {

using core::Vec3;

// Unit vector; NaN for a zero vector, as the headers' orientations are checked before.
Vec3 unit(const Vec3& a) { return (1.0 / norm(a)) * a; }

std::string mm(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g", v);
  return s;
}

constexpr double kSamePositionMm = 0.01;

}  // namespace

StackLayout layoutStack(const std::vector<DicomFileHeader>& files, const std::vector<FrameRef>& frames) {
  StackLayout out;
  auto header = [&](const FrameRef& r) -> const FrameHeader& { return files[r.file].frames[r.frame]; };
  const FrameHeader& first = header(frames.front());
  const Vec3 rowDir = unit({first.orientation[0], first.orientation[1], first.orientation[2]});
  const Vec3 colDir = unit({first.orientation[3], first.orientation[4], first.orientation[5]});
  const Vec3 normal = cross(rowDir, colDir);
  const bool positioned = std::all_of(frames.begin(), frames.end(), [&](const FrameRef& r) { return header(r).hasGeometry; });

  // Sort along the normal; at one position, earlier time points first.
  struct Entry {
    FrameRef ref;
    double distanceMm;
  };
  std::vector<Entry> entries;
  for (const FrameRef& r : frames) entries.push_back({r, positioned ? dot(header(r).positionLps, normal) : 0.0});
  auto order = [&](const Entry& e) {
    const DicomFileHeader& f = files[e.ref.file];
    return std::make_tuple(header(e.ref).temporalIndex, f.instanceNumber, f.acquisitionNumber, e.ref.file, e.ref.frame);
  };
  // Sort by distance, then order each cluster of equal positions by time.
  std::sort(entries.begin(), entries.end(), [&](const Entry& a, const Entry& b) {
    return positioned ? a.distanceMm < b.distanceMm : order(a) < order(b);
  });
  for (size_t begin = 0; begin < entries.size();) {
    size_t end = begin + 1;
    while (end < entries.size() && entries[end].distanceMm - entries[end - 1].distanceMm <= kSamePositionMm) ++end;
    std::sort(entries.begin() + long(begin), entries.begin() + long(end),
              [&](const Entry& a, const Entry& b) { return order(a) < order(b); });
    begin = end;
  }

  std::vector<Entry> slices;
  std::vector<int> perPosition;
  for (const Entry& e : entries) {
    if (positioned && !slices.empty() && std::abs(e.distanceMm - slices.back().distanceMm) <= kSamePositionMm) {
      ++perPosition.back();
      continue;
    }
    slices.push_back(e);
    perPosition.push_back(1);
  }
  if (!positioned) {
    slices = entries;
    perPosition.assign(entries.size(), 1);
    out.warnings.push_back("no ImagePositionPatient/ImageOrientationPatient: slices stacked in instance order, 1 mm apart");
  }
  const int n = int(slices.size());
  const auto [fewest, most] = std::minmax_element(perPosition.begin(), perPosition.end());
  if (*most > 1) {
    if (*fewest == *most) {
      out.warnings.push_back("series holds " + std::to_string(*most) + " volumes (4D) of " + std::to_string(n) +
                             " slices; loaded the first");
    } else {
      out.warnings.push_back(std::to_string(frames.size() - size_t(n)) +
                             " images share a slice position with another; kept the first at each position");
    }
  }

  core::Grid& g = out.grid;
  const DicomFileHeader& f0 = files[slices.front().ref.file];
  g.dims = {f0.sliceColumns(), f0.sliceRows(), n};
  const FrameHeader& h0 = header(slices.front().ref);
  g.originLps = positioned ? h0.positionLps : Vec3{0, 0, 0};
  Vec3 stackDir = normal;
  double stepMm = 1.0;
  if (positioned && n > 1) {
    std::vector<double> gaps;
    for (int k = 1; k < n; ++k) gaps.push_back(slices[k].distanceMm - slices[k - 1].distanceMm);
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double medianGap = sorted[sorted.size() / 2];
    const auto [minGap, maxGap] = std::minmax_element(gaps.begin(), gaps.end());
    double stepAlongNormal = medianGap;
    const double range = slices.back().distanceMm - slices.front().distanceMm;
    // A hostile or corrupt position (one slice a kilometre away) would ask for millions of
    // resampled slices: beyond a few times the real count the stack is kept as it is.
    const bool resampleable = range / medianGap < 4.0 * n + 16;
    if (*maxGap - *minGap > 0.01 * medianGap + 0.01 && !resampleable) {
      out.warnings.push_back("uneven slice spacing: gaps " + mm(*minGap) + " to " + mm(*maxGap) +
                             " mm, too uneven to resample; slices placed " + mm(medianGap) + " mm apart");
    } else if (*maxGap - *minGap > 0.01 * medianGap + 0.01) {
      // Uneven gaps (a missing slice, variable table feed): resample onto a regular grid
      // from the first to the last slice, about the median gap apart, by linear
      // interpolation along the stack, so every position stays true.
      const int outSlices = int(std::ceil(range / medianGap - 1e-6)) + 1;
      stepAlongNormal = range / (outSlices - 1);
      int below = 0;
      for (int k = 0; k < outSlices; ++k) {
        const double d = slices.front().distanceMm + k * stepAlongNormal;
        while (below + 2 < n && slices[size_t(below) + 1].distanceMm <= d) ++below;
        const double a = slices[size_t(below)].distanceMm, b = slices[size_t(below) + 1].distanceMm;
        out.resample.push_back({below, std::clamp((d - a) / (b - a), 0.0, 1.0)});
      }
      g.dims[2] = outSlices;
      out.warnings.push_back("uneven slice spacing: gaps " + mm(*minGap) + " to " + mm(*maxGap) + " mm; resampled " +
                             std::to_string(n) + " slices to " + std::to_string(outSlices) + " at " +
                             mm(stepAlongNormal) + " mm by linear interpolation along the stack");
    }
    // The stack axis: from the first to the last slice, per mm along the normal. Its
    // in-plane part is the shear of a gantry tilt; it is kept, not resampled.
    const Vec3 span = header(slices.back().ref).positionLps - h0.positionLps;
    const Vec3 perMm = (1.0 / (slices.back().distanceMm - slices.front().distanceMm)) * span;
    stackDir = unit(perMm);
    stepMm = stepAlongNormal * norm(perMm);
    const double tiltDeg = std::acos(std::min(1.0, dot(stackDir, normal))) * 180.0 / M_PI;
    if (tiltDeg > 0.01) {
      out.warnings.push_back("gantry tilt " + mm(tiltDeg) +
                             " degrees: kept as a sheared grid (slice axis not perpendicular to the slices)");
    }
  }
  g.spacingMm = {h0.pixelSpacingMm[1], h0.pixelSpacingMm[0], stepMm};
  if (h0.pixelSpacingInvalid) out.warnings.push_back("PixelSpacing not a positive number: 1 mm assumed");
  for (int r = 0; r < 3; ++r) {
    g.direction[r * 3 + 0] = rowDir[r];
    g.direction[r * 3 + 1] = colDir[r];
    g.direction[r * 3 + 2] = stackDir[r];
  }
  for (const Entry& e : slices) out.slices.push_back(e.ref);
  return out;
}

}  // namespace io::detail
