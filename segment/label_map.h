// A label volume on a series' grid: one byte per voxel (0 = background, 1..255 = segments),
// x fastest, then y, then z, exactly the voxel order of io::Volume. Standard library only.
#pragma once
#include <array>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

#include "core/grid.h"
#include "core/volume_view.h"

namespace segment {

// Zeroed storage from calloc, whose large blocks are fresh pages the kernel zeroes on first
// touch: a 512^3 map costs nothing until a segment is written into it (a value-initialised
// std::vector would write all 134 MB first).
template <class T>
struct ZeroedAllocator {
  using value_type = T;
  ZeroedAllocator() = default;
  template <class U>
  ZeroedAllocator(const ZeroedAllocator<U>&) {}
  T* allocate(std::size_t n) {
    if (void* p = std::calloc(n, sizeof(T))) return static_cast<T*>(p);
    throw std::bad_alloc();
  }
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <class U>
  void construct(U*) {}  // value-initialisation: calloc zeroed it already
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
  template <class U>
  bool operator==(const ZeroedAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const ZeroedAllocator<U>&) const { return false; }
};
using LabelVoxels = std::vector<uint8_t, ZeroedAllocator<uint8_t>>;

struct LabelMap {
  core::Grid grid;
  LabelVoxels voxels;  // grid.voxelCount() bytes

  LabelMap() = default;
  explicit LabelMap(const core::Grid& g) : grid(g), voxels(static_cast<size_t>(g.voxelCount())) {}
  int64_t index(int64_t i, int64_t j, int64_t k) const { return i + grid.dims[0] * (j + grid.dims[1] * k); }
};

// Inclusive-exclusive index box [lo, hi) per axis; empty when any lo >= hi.
struct Box {
  std::array<int64_t, 3> lo{0, 0, 0}, hi{0, 0, 0};
  bool empty() const { return lo[0] >= hi[0] || lo[1] >= hi[1] || lo[2] >= hi[2]; }
};

// The box around every voxel holding `label` (0: any non-zero label). Skips zero words, so a
// 512^3 map is scanned in ~15 ms.
Box boundingBox(const LabelMap& map, uint8_t label = 0);
// box grown by `margin` voxels per axis, clipped to the grid.
Box grownBox(const Box& box, const std::array<int64_t, 3>& margin, const std::array<int64_t, 3>& dims);

// Volume of one voxel in mm^3: |det(direction)| * sx * sy * sz (sheared grids included).
double voxelVolumeMm3(const core::Grid& grid);
int64_t countLabel(const LabelMap& map, uint8_t label);

// The value (HU for CT) of voxel n of a view: the stored voxel through its rescale.
double valueAt(const core::VolumeView& view, int64_t n);

}  // namespace segment
