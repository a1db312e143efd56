#include "ui/segment/segment_state.h"

#include <algorithm>
#include <stdexcept>

namespace ui {

int64_t SegmentMask::voxelCount() const {
  return std::count(inside.begin(), inside.end(), uint8_t(1));
}

bool SegmentMask::at(int64_t i, int64_t j, int64_t k) const {
  if (i < box.lo[0] || j < box.lo[1] || k < box.lo[2] || i >= box.hi[0] || j >= box.hi[1] || k >= box.hi[2])
    return false;
  const std::array<int64_t, 3> s = size();
  return inside[size_t((i - box.lo[0]) + s[0] * ((j - box.lo[1]) + s[1] * (k - box.lo[2])))] != 0;
}

bool sameGrid(const core::Grid& a, const core::Grid& b) {
  return a.dims == b.dims && a.spacingMm.x == b.spacingMm.x && a.spacingMm.y == b.spacingMm.y &&
         a.spacingMm.z == b.spacingMm.z && a.originLps.x == b.originLps.x && a.originLps.y == b.originLps.y &&
         a.originLps.z == b.originLps.z && a.direction == b.direction;
}

bool Segment::operator==(const Segment& o) const {
  if (id != o.id || name != o.name || colour != o.colour || opacity != o.opacity || visible != o.visible ||
      frameOfReferenceUid != o.frameOfReferenceUid)
    return false;
  if (mask == o.mask) return true;
  if (!mask || !o.mask) return false;
  return sameGrid(mask->grid, o.mask->grid) && mask->box.lo == o.mask->box.lo && mask->box.hi == o.mask->box.hi &&
         mask->inside == o.mask->inside;
}

segment::LabelMap labelMapOf(const SegmentMask& mask, uint8_t label) {
  segment::LabelMap map(mask.grid);
  if (mask.box.empty()) return map;
  const std::array<int64_t, 3> s = mask.size();
  size_t n = 0;
  for (int64_t k = mask.box.lo[2]; k < mask.box.hi[2]; ++k)
    for (int64_t j = mask.box.lo[1]; j < mask.box.hi[1]; ++j) {
      uint8_t* row = map.voxels.data() + map.index(mask.box.lo[0], j, k);
      for (int64_t i = 0; i < s[0]; ++i, ++n)
        if (mask.inside[n]) row[i] = label;
    }
  return map;
}

std::shared_ptr<const SegmentMask> maskOf(const segment::LabelMap& map, uint8_t label, const segment::Box& within) {
  auto mask = std::make_shared<SegmentMask>();
  mask->grid = map.grid;
  segment::Box b;
  b.lo = {within.hi[0], within.hi[1], within.hi[2]};
  b.hi = {within.lo[0], within.lo[1], within.lo[2]};
  for (int64_t k = within.lo[2]; k < within.hi[2]; ++k)
    for (int64_t j = within.lo[1]; j < within.hi[1]; ++j) {
      const uint8_t* row = map.voxels.data() + map.index(0, j, k);
      for (int64_t i = within.lo[0]; i < within.hi[0]; ++i)
        if (row[i] == label) {
          b.lo = {std::min(b.lo[0], i), std::min(b.lo[1], j), std::min(b.lo[2], k)};
          b.hi = {std::max(b.hi[0], i + 1), std::max(b.hi[1], j + 1), std::max(b.hi[2], k + 1)};
        }
    }
  if (b.empty()) return mask;  // no voxel: an empty box
  mask->box = b;
  const std::array<int64_t, 3> s = mask->size();
  mask->inside.assign(size_t(s[0] * s[1] * s[2]), 0);
  size_t n = 0;
  for (int64_t k = b.lo[2]; k < b.hi[2]; ++k)
    for (int64_t j = b.lo[1]; j < b.hi[1]; ++j) {
      const uint8_t* row = map.voxels.data() + map.index(b.lo[0], j, k);
      for (int64_t i = 0; i < s[0]; ++i, ++n) mask->inside[n] = row[i] == label ? 1 : 0;
    }
  return mask;
}

namespace {
void putVarint(std::vector<uint8_t>& out, uint64_t v) {
  while (v >= 0x80) {
    out.push_back(uint8_t(v | 0x80));
    v >>= 7;
  }
  out.push_back(uint8_t(v));
}
}  // namespace

std::vector<uint8_t> runLengthEncode(const std::vector<uint8_t>& inside) {
  std::vector<uint8_t> out;
  uint8_t value = 0;
  uint64_t run = 0;
  for (uint8_t v : inside) {
    const uint8_t b = v ? 1 : 0;
    if (b == value) {
      ++run;
      continue;
    }
    putVarint(out, run);
    value = b;
    run = 1;
  }
  putVarint(out, run);
  return out;
}

std::vector<uint8_t> runLengthDecode(const std::vector<uint8_t>& code, size_t voxels) {
  std::vector<uint8_t> out;
  out.reserve(voxels);
  uint8_t value = 0;
  size_t p = 0;
  while (p < code.size()) {
    uint64_t run = 0;
    int shift = 0;
    for (;;) {
      if (p >= code.size() || shift > 56) throw std::runtime_error("a segment's runs are cut short");
      const uint8_t byte = code[p++];
      run |= uint64_t(byte & 0x7f) << shift;
      shift += 7;
      if (!(byte & 0x80)) break;
    }
    if (run > voxels - out.size()) throw std::runtime_error("a segment's runs overrun its box");
    out.insert(out.end(), size_t(run), value);
    value ^= 1;
  }
  if (out.size() != voxels) throw std::runtime_error("a segment's runs do not fill its box");
  return out;
}

std::array<uint8_t, 3> segmentColour(int n) {
  static const std::array<std::array<uint8_t, 3>, 8> palette{{{230, 80, 60},
                                                              {60, 180, 230},
                                                              {120, 220, 80},
                                                              {240, 200, 40},
                                                              {200, 90, 220},
                                                              {40, 210, 180},
                                                              {250, 140, 40},
                                                              {150, 150, 255}}};
  return palette[size_t(((n % 8) + 8) % 8)];
}

}  // namespace ui
