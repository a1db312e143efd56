#include "render/space_leap_min_max.h"

#include <algorithm>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace render {
namespace {

// VTK's block count: four cells a block, at least one (InternalRequestUpdateExtent).
int blockCount(int voxels) { return voxels < 2 ? 1 : (voxels - 2) / 4 + 1; }

// Block b covers voxels [4b, 4b + 4] of an axis, clipped to the volume. (VTK adds each voxel
// k to blocks (k-1)/4 .. k/4, the last voxel to (k-1)/4 only: the same sets.)
int firstVoxel(int block) { return 4 * block; }
int lastVoxel(int block, int voxels) { return std::min(4 * block + 4, voxels - 1); }

// Values offset by the type's lowest, so that every type's fits an unsigned short in order.
template <class T>
unsigned short offset(T v) {
  return static_cast<unsigned short>(static_cast<int>(v) - static_cast<int>(std::numeric_limits<T>::min()));
}

template <class T>
void minMaxOfSlabs(const T* data, const int dim[3], const int blocks[3], int begin, int end, unsigned short* table) {
  const size_t rowBlocks = size_t(blocks[0]), sliceBlocks = rowBlocks * size_t(blocks[1]);
  std::vector<unsigned short> rowLow(rowBlocks), rowHigh(rowBlocks);
  for (int bz = begin; bz < end; ++bz) {
    unsigned short* layer = table + 3 * size_t(bz) * sliceBlocks;
    for (int z = firstVoxel(bz); z <= lastVoxel(bz, dim[2]); ++z)
      for (int y = 0; y < dim[1]; ++y) {
        const T* row = data + (size_t(z) * size_t(dim[1]) + size_t(y)) * size_t(dim[0]);
        for (int bx = 0; bx < blocks[0]; ++bx) {
          T lo = row[firstVoxel(bx)], hi = lo;
          for (int x = firstVoxel(bx) + 1; x <= lastVoxel(bx, dim[0]); ++x) {
            lo = std::min(lo, row[x]);
            hi = std::max(hi, row[x]);
          }
          rowLow[size_t(bx)] = offset(lo);
          rowHigh[size_t(bx)] = offset(hi);
        }
        // The blocks whose rows hold y: (y-1)/4 .. y/4, within the volume's blocks.
        const int byFirst = y < 1 ? 0 : (y - 1) / 4, byLast = std::min(y / 4, blocks[1] - 1);
        for (int by = byFirst; by <= byLast; ++by) {
          unsigned short* b = layer + 3 * size_t(by) * rowBlocks;
          for (size_t bx = 0; bx < rowBlocks; ++bx, b += 3) {
            b[0] = std::min(b[0], rowLow[bx]);
            b[1] = std::max(b[1], rowHigh[bx]);
          }
        }
      }
  }
}

}  // namespace

SpaceLeapMinMax::SpaceLeapMinMax(const RayCastVoxels& input) : input_(input) {
  for (int a = 0; a < 3; ++a) table_.dims[a] = blockCount(input.dims[a]);
  const size_t n = size_t(table_.dims[0]) * size_t(table_.dims[1]) * size_t(table_.dims[2]);
  table_.values.reset(new unsigned short[3 * n]);
  for (size_t b = 0; b < n; ++b) {  // as VTK clears its output
    table_.values[3 * b] = 0xffff;
    table_.values[3 * b + 1] = 0;
    table_.values[3 * b + 2] = 0;
  }
}

void SpaceLeapMinMax::computeSlabs(int begin, int end) {
  visitVoxels(input_, [&](const auto* data) {
    minMaxOfSlabs(data, input_.dims, table_.dims, begin, end, table_.values.get());
  });
}

SpaceLeapTable SpaceLeapMinMax::take() {
  const size_t n = size_t(table_.dims[0]) * size_t(table_.dims[1]) * size_t(table_.dims[2]);
  unsigned short* v = table_.values.get();
  unsigned short lowest = 0xffff, highest = 0;
  for (size_t b = 0; b < n; ++b) {
    lowest = std::min(lowest, v[3 * b]);
    highest = std::max(highest, v[3 * b + 1]);
  }
  int bias = 0;  // offset()'s
  visitVoxels(input_, [&bias](const auto* data) {
    bias = std::numeric_limits<std::remove_cv_t<std::remove_pointer_t<decltype(data)>>>::min();
  });
  const double low = lowest + bias, high = highest + bias;
  // UpdateColorTable's mapping for integer data: a shift, and a scale only past 32,767 values.
  const float shift = static_cast<float>(-low);
  const float scale = high - low > 32767 ? static_cast<float>(32767.0 / (high - low)) : 1.0f;
  // The index of each voxel is monotonic in its value, so a block's lowest and highest index
  // are those of its lowest and highest value (VTK converts every voxel: the same result).
  const auto index = [shift, scale, bias](unsigned short offsetValue) {
    return static_cast<unsigned short>((static_cast<float>(offsetValue + bias) + shift) * scale);
  };
  for (size_t b = 0; b < n; ++b) {
    v[3 * b] = index(v[3 * b]);
    v[3 * b + 1] = index(v[3 * b + 1]);
  }
  return std::move(table_);
}

}  // namespace render
