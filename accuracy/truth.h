// Ground truth for the study: which structure dominates a ray's pixel, computed from exact
// piecewise-constant profiles (phantoms) or a very finely sampled field (real volumes), by
// compositing the segments in closed form. Independent of picking's sampling code.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "picking/ray.h"
#include "picking/scene.h"
#include "phantom/model.h"
#include "accuracy/study_case.h"

namespace accuracy {

// A piece of the ray with one value, attributed to one structure ("" = transparent gap).
struct LabelledSegment {
  double startMm = 0;
  double endMm = 0;
  double value = 0;
  std::string structure;
};

struct SpanMm {
  double enterMm = 0;
  double exitMm = 0;
};

// The part of the ray inside the volume's box of voxel centres (0..dims-1 in index space),
// by a slab test of its own; nullopt when the ray misses. `ray` must have a unit direction.
std::optional<SpanMm> volumeSpan(const picking::VolumeView& volume, const picking::Ray& ray);

// Exact segments between every shape boundary on [span], each labelled with the name of the
// shape that owns it (the last one containing its midpoint) or "background".
std::vector<LabelledSegment> phantomSegments(const phantom::Phantom& phantom, const picking::Ray& ray,
                                             SpanMm span);

// The trilinear field of the voxels sampled every stepMm on [span]; consecutive visible
// pieces (opacity > 0 under `tf`) form one structure, labelled "run 1", "run 2", ...
std::vector<LabelledSegment> sampledFieldSegments(const picking::VolumeView& volume, const picking::Ray& ray,
                                                  SpanMm span, double stepMm,
                                                  const picking::TransferFunction& tf);

// Front-to-back compositing of the segments in closed form (segment opacity
// 1 - (1 - a)^(length / unit distance)); consecutive segments of one structure add up.
// The structure with the largest contribution wins (the front-most of equals); nullopt
// when nothing along the ray is visible.
std::optional<Truth> dominantStructure(const std::vector<LabelledSegment>& segments,
                                       const picking::TransferFunction& tf);

// The tolerance rule: a quarter of the structure's thickness along the ray, but never less
// than the volume's largest voxel spacing (what the data can resolve).
double toleranceMm(const Truth& truth, const picking::VolumeView& volume);

}  // namespace accuracy
