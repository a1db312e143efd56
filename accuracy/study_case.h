// One case of the pick study: a scene as the workstation renders it, the ray through the
// clicked pixel, and the analytic truth for the structure the picture shows there.
#pragma once
#include <memory>
#include <string>

#include "picking/ray.h"
#include "picking/scene.h"

namespace accuracy {

// The visually dominant structure along the ray (the one contributing the most opacity to
// the pixel), from the exact, noise-free model: ray parameters in mm along the unit ray.
struct Truth {
  std::string structure;  // shape name (phantom) or "run N" (sampled real volume)
  double sFrontMm = 0;
  double sBackMm = 0;
  double contribution = 0;  // its share of the pixel's opacity, 0..1
  double runnerUpContribution = 0;
  double sCentreMm() const { return 0.5 * (sFrontMm + sBackMm); }
  double thicknessMm() const { return sBackMm - sFrontMm; }
};

struct StudyCase {
  std::string name;      // unique, kebab-case
  std::string category;  // e.g. "transparent-shells", "foggy-tf", "demo-anatomy"
  std::string description;
  std::shared_ptr<const void> voxelOwner;  // keeps scene.volume.voxels alive
  picking::Scene scene;
  picking::Ray ray;  // unit direction, origin outside the volume
  std::string designedStructure;  // what the case was built to show (checked against truth)
  Truth truth;
  double toleranceMm = 0;
};

}  // namespace accuracy
