#include "render/shading_normals.h"

#include <vtkDirectionEncoder.h>
#include <vtkType.h>

#include <cmath>
#include <vector>

namespace render {

namespace {

// Slices [zBegin, zEnd) of a run ending before zLimit, VTK 9.1's arithmetic step by step (types
// included), so that every encoded direction is the one VTK would store.
template <class T>
void normalsOfSlices(const T* data, const int dim[3], const double spacing[3], int zBegin, int zEnd, int zLimit,
                     vtkDirectionEncoder& encoder, unsigned short* out) {
  const double avgSpacing = (spacing[0] + spacing[1] + spacing[2]) / 3.0;
  const double aspect[3] = {spacing[0] * 2.0 / avgSpacing, spacing[1] * 2.0 / avgSpacing,
                            spacing[2] * 2.0 / avgSpacing};
  const vtkIdType yinc = dim[0];
  const vtkIdType zinc = yinc * dim[1];
  const int xhigh = dim[0];
  std::vector<int> dx(static_cast<size_t>(dim[0])), dy(dx.size()), dz(dx.size());
  // Uniform regions (air, padding outside the scanner's field of view) have no gradient: the
  // encoder's code for the zero vector, without its trigonometry.
  float zero[3] = {0, 0, 0};
  const auto zeroCode = static_cast<unsigned short>(encoder.GetEncodedDirection(zero));
  for (int z = zBegin; z < zEnd; ++z) {
    // VTK bounds the slice after by the run, not the volume: one-sided at each run's end.
    const int zBefore = z > 0 ? z - 1 : z;
    const int zAfter = z < zLimit - 1 ? z + 1 : z;
    for (int y = 0; y < dim[1]; ++y) {
      const T* row = data + z * zinc + y * yinc;
      dx[0] = row[0];
      for (int x = 1; x < xhigh; ++x) dx[x] = row[x - 1];
      for (int x = 0; x < xhigh - 1; ++x) dx[x] -= row[x + 1];
      dx[xhigh - 1] -= row[xhigh - 1];
      const T* before = data + z * zinc + (y > 0 ? y - 1 : y) * yinc;
      const T* after = data + z * zinc + (y < dim[1] - 1 ? y + 1 : y) * yinc;
      for (int x = 0; x < xhigh; ++x) dy[x] = before[x] - after[x];
      const T* below = data + zBefore * zinc + y * yinc;
      const T* above = data + zAfter * zinc + y * yinc;
      for (int x = 0; x < xhigh; ++x) dz[x] = below[x] - above[x];
      unsigned short* dir = out + z * zinc + y * yinc;
      for (int x = 0; x < xhigh; ++x) {
        if (dx[x] == 0 && dy[x] == 0 && dz[x] == 0) {
          dir[x] = zeroCode;
          continue;
        }
        float n[3] = {static_cast<float>(dx[x]), static_cast<float>(dy[x]), static_cast<float>(dz[x])};
        n[0] /= aspect[0];
        n[1] /= aspect[1];
        n[2] /= aspect[2];
        const float t = std::sqrt(static_cast<double>(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]));
        if (t > 0.0) {
          n[0] /= t;
          n[1] /= t;
          n[2] /= t;
        } else {
          n[0] = n[1] = n[2] = 0.0;
        }
        dir[x] = static_cast<unsigned short>(encoder.GetEncodedDirection(n));
      }
    }
  }
}

}  // namespace

int shadingRunStart(int run, int runs, int slices) {
  // VTK's split (in float, as it computes it).
  return static_cast<int>((static_cast<float>(run) / static_cast<float>(runs)) * slices);
}

void shadingNormalsOfSlices(const RayCastVoxels& input, int zBegin, int zEnd, int runEnd, vtkDirectionEncoder& encoder,
                            unsigned short* out) {
  visitVoxels(input, [&](const auto* data) {
    normalsOfSlices(data, input.dims, input.spacing, zBegin, zEnd, runEnd, encoder, out);
  });
}

}  // namespace render
