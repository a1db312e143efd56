// Transfer functions in stored, rescaled units (HU for CT), as in docs/design.md.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "picking/rescale.h"

namespace picking {

// Piecewise-linear function, clamped outside its points (as vtkPiecewiseFunction).
struct PiecewiseLinear {
  std::vector<std::array<double, 2>> points;  // (x, y), sorted by x
  double operator()(double x) const;
};

struct TransferFunction {
  std::string name;
  PiecewiseLinear scalarOpacity;
  std::vector<std::array<double, 4>> color;  // (x, r, g, b); does not affect picking
  PiecewiseLinear gradientOpacity;           // empty = none
  double opacityUnitDistanceMm = 1.0;
  bool shade = false;                        // does not affect picking
  double sampleDistanceMm = 0.0;             // 0 = not specified by the TF
};

// The functions in voxel units, for a volume whose voxels map to values through `r` (both
// consumers of a Scene use these: the renderer's texture and the picker's samples hold voxels).
PiecewiseLinear scalarInVoxelUnits(const PiecewiseLinear& f, const Rescale& r);
PiecewiseLinear gradientInVoxelUnits(const PiecewiseLinear& f, const Rescale& r);  // |grad| scales by 1/slope
std::vector<std::array<double, 4>> colorInVoxelUnits(const std::vector<std::array<double, 4>>& color, const Rescale& r);

// Built-in presets: ct-bone, ct-soft-tissue, ct-angio, ct-foggy, mr-default (at least).
std::vector<std::string> presetNames();
// Throws std::invalid_argument naming the unknown preset.
TransferFunction preset(const std::string& name);

}  // namespace picking
