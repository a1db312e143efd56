#include "segment/measure.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace segment {

Quantities measure(const LabelMap& map, uint8_t label, const core::VolumeView& values, const Mesh* mesh,
                   const Box* within) {
  Quantities q;
  const Box b = within ? *within : boundingBox(map, label);
  if (b.empty()) return q;
  double sum = 0, sum2 = 0;
  q.min = std::numeric_limits<double>::infinity();
  q.max = -q.min;
  const bool haveValues = values.voxels && values.grid.dims == map.grid.dims;
  for (int64_t k = b.lo[2]; k < b.hi[2]; ++k)
    for (int64_t j = b.lo[1]; j < b.hi[1]; ++j)
      for (int64_t i = b.lo[0]; i < b.hi[0]; ++i) {
        const int64_t n = map.index(i, j, k);
        if (map.voxels[size_t(n)] != label) continue;
        ++q.voxels;
        if (!haveValues) continue;
        const double v = valueAt(values, n);
        sum += v;
        sum2 += v * v;
        q.min = std::min(q.min, v);
        q.max = std::max(q.max, v);
      }
  const double count = double(q.voxels);
  q.volumeMl = count * voxelVolumeMm3(map.grid) / 1000;
  if (haveValues) {
    q.mean = sum / count;
    q.sd = q.voxels > 1 ? std::sqrt(std::max(0.0, (sum2 - count * q.mean * q.mean) / (count - 1))) : 0;
  } else {
    q.min = q.max = 0;
  }
  Mesh own;
  if (!mesh) {
    own = labelSurface(map, label, 0.5, &b);
    mesh = &own;
  }
  q.surfaceMm2 = surfaceAreaMm2(*mesh);
  q.meshVolumeMl = enclosedVolumeMm3(*mesh) / 1000;
  q.maxDiameterMm = maxDiameterMm(*mesh);
  return q;
}

}  // namespace segment
