#include "tests/render/reslice_phantoms.h"

#include <cmath>
#include <stdexcept>

#include "io/series.h"
#include "phantom/dicom_writer.h"
#include "phantom/model.h"
#include "tests/io/data_paths.h"

namespace rendertest {
namespace {

using core::Mat3;
using core::Vec3;

Mat3 rotation(int axis, double degrees) {
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  switch (axis) {
    case 0:
      return {1, 0, 0, 0, c, -s, 0, s, c};
    case 1:
      return {c, 0, s, 0, 1, 0, -s, 0, c};
    default:
      return {c, -s, 0, s, c, 0, 0, 0, 1};
  }
}

Mat3 times(const Mat3& a, const Mat3& b) {
  Mat3 m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) m[3 * r + c] += a[3 * r + k] * b[3 * k + c];
  return m;
}

// A body of soft tissue with a bright sphere, a dark one, a contrast-filled oblique vessel
// and a bone box: edges in every direction, values over a CT range.
phantom::Phantom body() {
  phantom::Phantom p;
  p.backgroundValue = -1000;
  p.add(phantom::Ellipsoid{phantom::frameRotated({0, 0, 0}, 2, 20), {30, 24, 28}}, 40, "body");
  p.add(phantom::Sphere{{8, -6, 4}, 7}, 300, "bright");
  p.add(phantom::Sphere{{-10, 8, -6}, 6}, -400, "dark");
  p.add(phantom::Cylinder{{-20, -15, -20}, {18, 12, 22}, 3}, 500, "vessel");
  p.add(phantom::Box{{-6, 10, 6}, {4, 18, 14}}, 900, "bone");
  return p;
}

// Centres the grid's voxel box on the LPS origin.
core::Grid centred(core::Grid g) {
  g.originLps = {0, 0, 0};
  const Vec3 far = g.indexToLps(g.dims[0] - 1, g.dims[1] - 1, g.dims[2] - 1);
  g.originLps = -0.5 * far;
  return g;
}

}  // namespace

const char* gridName(GridKind kind) {
  switch (kind) {
    case GridKind::Oblique:
      return "oblique";
    case GridKind::Anisotropic:
      return "anisotropic";
    case GridKind::Tilted:
      return "tilted";
  }
  return "";
}

core::Grid phantomGrid(GridKind kind) {
  core::Grid g;
  switch (kind) {
    case GridKind::Oblique:  // rotated about all three axes, slightly anisotropic
      g.dims = {56, 52, 40};
      g.spacingMm = {1.2, 1.2, 1.6};
      g.direction = times(rotation(2, 25), times(rotation(0, 15), rotation(1, -10)));
      return centred(g);
    case GridKind::Anisotropic:  // thick slices, unequal pixels
      g.dims = {64, 44, 24};
      g.spacingMm = {0.95, 1.4, 3.0};
      return centred(g);
    case GridKind::Tilted:  // 20 degrees of gantry tilt: a sheared direction
      g.dims = {60, 52, 30};
      g.spacingMm = {1.1, 1.1, 2.2};
      return centred(phantom::withGantryTilt(g, 20));
  }
  throw std::logic_error("unknown grid kind");
}

PhantomSeries writeAndLoadPhantom(GridKind kind, const std::string& folder) {
  const std::string dir = iotest::scratchFolder(folder);
  phantom::SeriesOptions options;
  options.rescaleSlope = 0.5;
  options.rescaleIntercept = -1024;
  options.gantryTiltDeg = kind == GridKind::Tilted ? 20 : 0;
  options.voxelize.supersample = 2;  // partial-volume edges, as a scanner's
  phantom::writeSeries(body(), phantomGrid(kind), options, dir);
  const auto series = io::scanFolder(dir);
  if (series.size() != 1) throw std::runtime_error("expected one phantom series");
  return {dir, io::loadSeries(series[0])};
}

}  // namespace rendertest
