// Sightline phantom model: analytic CT-like anatomy with exact ground truth. std only.
//
// API in one glance (namespace phantom, LPS millimetres throughout):
//   shapes.h   Sphere, Ellipsoid, SphericalShell, Cylinder, EllipticCylinder, Capsule, Box,
//              OrientedBox (= Solid); Shape{solid, value, name};
//              contains(solid, p), intersect(solid, ray) -> vector<Span{entryMm, exitMm}>
//   model.h    Phantom{backgroundValue, shapes}: later shapes override earlier ones;
//              valueAt(p); spans(ray) per shape; profile(ray, lengthMm) = the exact
//              piecewise-constant value along the ray
//   voxelize.h core::Grid{dims, spacingMm, originLps, direction}, world = origin + D*(spacing.*ijk);
//              voxelize(phantom, grid, VoxelizeOptions{type, noiseSigma, seed, supersample})
//              -> Voxels (x fastest; int16 or float)
//   anatomy.h  demoAnatomy() (abdomen CT in HU), demoGrid(), demoStudy() (voxels in memory)
// Ray parameters are mm along the normalised ray direction from the ray origin, t >= 0.
#pragma once
#include <string>
#include <vector>

#include "phantom/shapes.h"

namespace phantom {

// The spans of one shape along a ray, before any overriding by later shapes.
struct ShapeSpans {
  int shapeIndex = 0;
  std::string name;
  double value = 0;
  std::vector<Span> spans;
};

// A piece of the ray where the phantom's value is constant.
struct Segment {
  double startMm = 0;
  double endMm = 0;
  double value = 0;
};

struct Phantom {
  double backgroundValue = 0;
  std::vector<Shape> shapes;  // in painting order: a later shape wins where it is inside

  Phantom& add(Solid solid, double value, std::string name = {});
  // The value of the last shape containing the point, else the background.
  double valueAt(Vec3 pointLps) const;
  // Every shape the ray enters (t >= 0), in shape order, with its exact entry/exit.
  std::vector<ShapeSpans> spans(const Ray& ray) const;
  // The value along the ray from t = 0 to lengthMm as contiguous constant segments
  // (neighbours with equal values merged): the exact truth a sampled ray approximates.
  std::vector<Segment> profile(const Ray& ray, double lengthMm) const;
  // Index of the first shape with this name, or -1.
  int find(const std::string& name) const;
};

}  // namespace phantom
