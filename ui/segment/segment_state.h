// A segment as the study's document holds it (docs/segment.md, "In the workstation"): a
// name, a colour, the Frame of Reference it was made in and its voxels, a mask cropped to
// the box around them on the grid of the series it was grown on. The mask is immutable and
// shared: an edit makes a new one and the undo step holds the old and the new pointer, so a
// snapshot of the document costs a pointer per segment, not a volume.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/grid.h"
#include "segment/label_map.h"

namespace ui {

struct SegmentMask {
  core::Grid grid;               // the series' grid the voxels lie on
  segment::Box box;              // [lo, hi) voxel indices of the grid; empty: no voxel
  std::vector<uint8_t> inside;   // 1 per voxel of the box (x fastest), 0 or 1

  int64_t voxelCount() const;
  std::array<int64_t, 3> size() const { return {box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]}; }
  bool at(int64_t i, int64_t j, int64_t k) const;  // any index of the grid (false outside the box)
  size_t bytes() const { return sizeof(*this) + inside.capacity(); }
};

struct Segment {
  int id = 0;  // stable while the document lives (a row is found again after undo)
  std::string name;
  std::array<uint8_t, 3> colour{230, 80, 60};
  // How its surface is drawn in the 3D view and crossed by the pick (a scene surface,
  // picking/surface.h): opacity per crossing; hidden is neither drawn (3D view, panes) nor picked.
  double opacity = 1.0;
  bool visible = true;
  std::string frameOfReferenceUid;
  std::shared_ptr<const SegmentMask> mask;  // never null in a document

  bool operator==(const Segment& o) const;  // by pointer, else by voxels (a session read back)
  bool operator!=(const Segment& o) const { return !(*this == o); }
};

bool sameGrid(const core::Grid& a, const core::Grid& b);

// The mask as a label map on its whole grid (label where inside; calloc storage, so only
// the box's pages are touched), and back: the voxels of `label` within `within` (a box known
// to hold all of them) cropped to their own box.
segment::LabelMap labelMapOf(const SegmentMask& mask, uint8_t label = 1);
std::shared_ptr<const SegmentMask> maskOf(const segment::LabelMap& map, uint8_t label, const segment::Box& within);

// Run-length code of the mask's box (sessions and autosave): alternating runs of 0 and 1,
// starting with 0, each an unsigned LEB128 varint. decode throws std::runtime_error when the
// runs do not fill `voxels` exactly.
std::vector<uint8_t> runLengthEncode(const std::vector<uint8_t>& inside);
std::vector<uint8_t> runLengthDecode(const std::vector<uint8_t>& code, size_t voxels);

// The colours new segments take in turn (distinct on grey images and on the DVR).
std::array<uint8_t, 3> segmentColour(int n);

}  // namespace ui
