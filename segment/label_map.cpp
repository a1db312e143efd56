#include "segment/label_map.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace segment {

Box boundingBox(const LabelMap& map, uint8_t label) {
  const auto& d = map.grid.dims;
  Box b{{d[0], d[1], d[2]}, {0, 0, 0}};
  const uint8_t* v = map.voxels.data();
  const int64_t rowLength = d[0];
  for (int64_t k = 0; k < d[2]; ++k)
    for (int64_t j = 0; j < d[1]; ++j) {
      const uint8_t* row = v + rowLength * (j + d[1] * k);
      int64_t i = 0;
      int64_t first = -1, last = -1;
      while (i < rowLength) {
        if (i + 8 <= rowLength) {
          uint64_t word;
          std::memcpy(&word, row + i, 8);
          if (word == 0) {
            i += 8;
            continue;
          }
        }
        const int64_t end = std::min(rowLength, i + 8);
        for (; i < end; ++i)
          if (label == 0 ? row[i] != 0 : row[i] == label) {
            if (first < 0) first = i;
            last = i;
          }
      }
      if (first < 0) continue;
      b.lo[0] = std::min(b.lo[0], first);
      b.hi[0] = std::max(b.hi[0], last + 1);
      b.lo[1] = std::min(b.lo[1], j);
      b.hi[1] = std::max(b.hi[1], j + 1);
      b.lo[2] = std::min(b.lo[2], k);
      b.hi[2] = std::max(b.hi[2], k + 1);
    }
  return b;
}

Box grownBox(const Box& box, const std::array<int64_t, 3>& margin, const std::array<int64_t, 3>& dims) {
  Box b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = std::max<int64_t>(0, box.lo[a] - margin[a]);
    b.hi[a] = std::min<int64_t>(dims[a], box.hi[a] + margin[a]);
  }
  return b;
}

double voxelVolumeMm3(const core::Grid& g) {
  const core::Mat3& m = g.direction;
  const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                     m[2] * (m[3] * m[7] - m[4] * m[6]);
  return std::fabs(det) * g.spacingMm.x * g.spacingMm.y * g.spacingMm.z;
}

int64_t countLabel(const LabelMap& map, uint8_t label) {
  return std::count(map.voxels.begin(), map.voxels.end(), label);
}

double valueAt(const core::VolumeView& view, int64_t n) {
  if (view.type == core::VoxelType::Int16) return view.rescale.value(static_cast<const int16_t*>(view.voxels)[n]);
  return static_cast<const float*>(view.voxels)[n];
}

}  // namespace segment
