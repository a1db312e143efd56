#include "render/space_leap_min_max.h"

#include <vtkType.h>

#include <algorithm>
#include <limits>

namespace render {
namespace {

// VTK's block count: four cells a block, at least one (InternalRequestUpdateExtent).
int blockCount(int voxels) { return voxels < 2 ? 1 : (voxels - 2) / 4 + 1; }

// Block b covers voxels [4b, 4b + 4] of an axis, clipped to the volume. (VTK adds each voxel
// k to blocks (k-1)/4 .. k/4, the last voxel to (k-1)/4 only: the same sets.)
int firstVoxel(int block) { return 4 * block; }
int lastVoxel(int block, int voxels) { return std::min(4 * block + 4, voxels - 1); }

template <class T>
void minMaxOfSlabs(const T* data, const int dim[3], const int blocks[3], int begin, int end, int32_t* lowest,
                   int32_t* highest) {
  const size_t rowBlocks = size_t(blocks[0]), sliceBlocks = rowBlocks * size_t(blocks[1]);
  std::vector<int32_t> rowLow(rowBlocks), rowHigh(rowBlocks);
  for (int bz = begin; bz < end; ++bz) {
    int32_t* low = lowest + size_t(bz) * sliceBlocks;
    int32_t* high = highest + size_t(bz) * sliceBlocks;
    for (int z = firstVoxel(bz); z <= lastVoxel(bz, dim[2]); ++z)
      for (int y = 0; y < dim[1]; ++y) {
        const T* row = data + (size_t(z) * size_t(dim[1]) + size_t(y)) * size_t(dim[0]);
        for (int bx = 0; bx < blocks[0]; ++bx) {
          int32_t lo = row[firstVoxel(bx)], hi = lo;
          for (int x = firstVoxel(bx) + 1; x <= lastVoxel(bx, dim[0]); ++x) {
            lo = std::min<int32_t>(lo, row[x]);
            hi = std::max<int32_t>(hi, row[x]);
          }
          rowLow[size_t(bx)] = lo;
          rowHigh[size_t(bx)] = hi;
        }
        // The blocks whose rows hold y: (y-1)/4 .. y/4, within the volume's blocks.
        const int byFirst = y < 1 ? 0 : (y - 1) / 4, byLast = std::min(y / 4, blocks[1] - 1);
        for (int by = byFirst; by <= byLast; ++by) {
          int32_t* l = low + size_t(by) * rowBlocks;
          int32_t* h = high + size_t(by) * rowBlocks;
          for (size_t bx = 0; bx < rowBlocks; ++bx) {
            l[bx] = std::min(l[bx], rowLow[bx]);
            h[bx] = std::max(h[bx], rowHigh[bx]);
          }
        }
      }
  }
}

}  // namespace

SpaceLeapMinMax::SpaceLeapMinMax(const RayCastVoxels& input)
    : input_(input), blocks_{blockCount(input.dims[0]), blockCount(input.dims[1]), blockCount(input.dims[2])} {
  const size_t n = size_t(blocks_[0]) * size_t(blocks_[1]) * size_t(blocks_[2]);
  lowest_.assign(n, std::numeric_limits<int32_t>::max());
  highest_.assign(n, std::numeric_limits<int32_t>::min());
}

void SpaceLeapMinMax::computeSlabs(int begin, int end) {
  const void* data = input_.voxels;
  const int* dim = input_.dims;
  switch (input_.scalarType) {
    case VTK_UNSIGNED_CHAR:
      minMaxOfSlabs(static_cast<const unsigned char*>(data), dim, blocks_, begin, end, lowest_.data(), highest_.data());
      break;
    case VTK_CHAR:
      minMaxOfSlabs(static_cast<const char*>(data), dim, blocks_, begin, end, lowest_.data(), highest_.data());
      break;
    case VTK_UNSIGNED_SHORT:
      minMaxOfSlabs(static_cast<const unsigned short*>(data), dim, blocks_, begin, end, lowest_.data(), highest_.data());
      break;
    default:
      minMaxOfSlabs(static_cast<const short*>(data), dim, blocks_, begin, end, lowest_.data(), highest_.data());
      break;
  }
}

SpaceLeapTable SpaceLeapMinMax::table() const {
  const double low = *std::min_element(lowest_.begin(), lowest_.end());
  const double high = *std::max_element(highest_.begin(), highest_.end());
  // UpdateColorTable's mapping for integer data: a shift, and a scale only past 32,767 values.
  const float shift = static_cast<float>(-low);
  const float scale = high - low > 32767 ? static_cast<float>(32767.0 / (high - low)) : 1.0f;
  // The index of each voxel is monotonic in its value, so a block's lowest and highest index
  // are those of its lowest and highest value (VTK converts every voxel: the same result).
  const auto index = [shift, scale](int32_t v) {
    return static_cast<unsigned short>((static_cast<float>(v) + shift) * scale);
  };
  SpaceLeapTable table;
  std::copy(blocks_, blocks_ + 3, table.dims);
  table.values.reset(new unsigned short[3 * lowest_.size()]);
  for (size_t b = 0; b < lowest_.size(); ++b) {
    table.values[3 * b] = index(lowest_[b]);
    table.values[3 * b + 1] = index(highest_[b]);
    table.values[3 * b + 2] = 0;
  }
  return table;
}

}  // namespace render
