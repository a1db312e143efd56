#include "io/mosaic.h"

#include <gdcmByteValue.h>
#include <gdcmDataElement.h>
#include <gdcmDataSet.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "io/dicom_values.h"

namespace io::detail {
namespace {

using core::Vec3;

// NumberOfImagesInMosaic is a US: more tiles than that is a damaged header, and would ask
// for that many frame entries.
constexpr int64_t kMostTiles = 65535;

bool hasImageTypeValue(const gdcm::DataSet& ds, const std::string& value) {
  const std::string type = textOf(ds, gdcmTag(core::tag::ImageType));
  size_t start = 0;
  while (start <= type.size()) {
    const size_t end = std::min(type.find('\\', start), type.size());
    std::string part = type.substr(start, end - start);
    while (!part.empty() && part.back() == ' ') part.pop_back();
    if (part == value) return true;
    start = end + 1;
  }
  return false;
}

// Element `element` of the private block that `creator` reserves in `group`
// ((gggg,00bb) = creator, its elements (gggg,bbee)); false when no block has that creator.
bool privateTag(const gdcm::DataSet& ds, uint16_t group, const std::string& creator, uint8_t element, gdcm::Tag& tag) {
  for (uint16_t block = 0x10; block <= 0xff; ++block) {
    if (textOf(ds, gdcm::Tag(group, block)) == creator) {
      tag = gdcm::Tag(group, uint16_t(block << 8 | element));
      return true;
    }
  }
  return false;
}

// NumberOfImagesInMosaic from (0019,xx0A) of Siemens' MR header block; 0 when absent.
int64_t privateTileCount(const gdcm::DataSet& ds) {
  for (const char* creator : {"SIEMENS MR HEADER", "SIEMENS CSA HEADER"}) {
    gdcm::Tag tag;
    if (privateTag(ds, 0x0019, creator, 0x0a, tag)) {
      const int64_t n = integerOf(ds, tag, 0);
      if (n > 0) return n;
    }
  }
  return 0;
}

// The bytes of the CSA Image Header Info (0029,xx10); "" when absent.
std::string csaImageHeader(const gdcm::DataSet& ds) {
  gdcm::Tag tag;
  if (!privateTag(ds, 0x0029, "SIEMENS CSA HEADER", 0x10, tag) || !ds.FindDataElement(tag)) return {};
  const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
  return bv ? std::string(bv->GetPointer(), bv->GetLength()) : std::string();
}

int64_t leInt32(const std::string& s, size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data() + at);
  return int32_t(uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24);
}

bool parseNumber(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && std::isfinite(value);
}

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

// A slice spacing to trust: positive, finite, below a kilometre.
bool usableSpacing(const std::vector<double>& v) { return !v.empty() && v[0] > 0 && v[0] < 1e6; }

}  // namespace

std::vector<std::string> csaItems(const std::string& csa, const std::string& name) {
  // SV10: "SV10", 4 unused bytes, tag count, 4 unused bytes; then per tag a 64-byte name,
  // VM, 4-byte VR, SyngoDT, item count and 4 unused bytes (84 bytes), then per item four
  // int32 (the second the value length) and the value, padded to 4 bytes.
  if (csa.size() < 16 || csa.compare(0, 4, "SV10") != 0) return {};
  const int64_t tagCount = leInt32(csa, 8);
  if (tagCount < 1 || tagCount > 1000) return {};
  size_t at = 16;
  for (int64_t t = 0; t < tagCount; ++t) {
    if (csa.size() - at < 84) return {};
    const std::string tagName(csa.data() + at, strnlen(csa.data() + at, 64));
    const int64_t vm = leInt32(csa, at + 64), itemCount = leInt32(csa, at + 76);
    at += 84;
    if (itemCount < 0 || itemCount > 1000) return {};
    std::vector<std::string> items;
    for (int64_t i = 0; i < itemCount; ++i) {
      if (csa.size() - at < 16) return {};
      const int64_t length = leInt32(csa, at + 4);
      at += 16;
      if (length < 0 || uint64_t(length) > csa.size() - at) return {};
      std::string value(csa.data() + at, strnlen(csa.data() + at, size_t(length)));
      const size_t first = value.find_first_not_of(' '), last = value.find_last_not_of(' ');
      value = first == std::string::npos ? std::string() : value.substr(first, last - first + 1);
      items.push_back(value);
      at = std::min(csa.size(), at + ((size_t(length) + 3) & ~size_t(3)));
    }
    if (tagName != name) continue;
    if (vm > 0 && int64_t(items.size()) > vm) items.resize(size_t(vm));  // the rest are unused slots
    while (!items.empty() && items.back().empty()) items.pop_back();
    return items;
  }
  return {};
}

MosaicHeader readMosaicHeader(const gdcm::DataSet& ds, const PixelFormat& px, const FrameHeader& image) {
  MosaicHeader m;
  if (!hasImageTypeValue(ds, "MOSAIC")) return m;
  const std::string csa = csaImageHeader(ds);
  int64_t tiles = privateTileCount(ds);
  if (tiles <= 0) {
    const std::vector<std::string> items = csaItems(csa, "NumberOfImagesInMosaic");
    double n = 0;
    if (!items.empty() && parseNumber(items[0], n) && n >= 1 && n <= double(kMostTiles)) tiles = int64_t(n);
  }
  if (tiles <= 0) {
    m.warning = "Siemens mosaic without NumberOfImagesInMosaic: loaded as the 2D mosaic image";
    return m;
  }
  int64_t perRow = 1;
  while (perRow * perRow < std::min(tiles, kMostTiles)) ++perRow;
  if (tiles > kMostTiles || px.numberOfFrames != 1 || px.samplesPerPixel != 1 || px.rows % perRow != 0 ||
      px.columns % perRow != 0 || px.rows < perRow || px.columns < perRow) {
    m.warning = "Siemens mosaic of " + std::to_string(tiles) + " images does not tile its " + std::to_string(px.columns) +
                "x" + std::to_string(px.rows) + " image: loaded as the 2D mosaic image";
    return m;
  }
  m.layout = {int(tiles), int(perRow), int(px.columns / perRow), int(px.rows / perRow)};

  // Tiles step along the normal of ImageOrientationPatient, or against it when the CSA
  // SliceNormalVector points the other way (a descending acquisition).
  const auto& o = image.orientation;
  const Vec3 row = unit({o[0], o[1], o[2]}), col = unit({o[3], o[4], o[5]});
  m.sliceDirection = unit(cross(row, col));
  const std::vector<std::string> normal = csaItems(csa, "SliceNormalVector");
  Vec3 csaNormal{0, 0, 0};
  bool haveNormal = normal.size() == 3;
  for (int a = 0; haveNormal && a < 3; ++a) haveNormal = parseNumber(normal[size_t(a)], csaNormal[a]);
  if (haveNormal && dot(csaNormal, m.sliceDirection) < 0) m.sliceDirection = -1.0 * m.sliceDirection;

  std::vector<double> spacing = numbersOf(ds, gdcmTag(core::tag::SpacingBetweenSlices));  // SpacingBetweenSlices
  if (!usableSpacing(spacing)) spacing = numbersOf(ds, gdcmTag(core::tag::SliceThickness));  // SliceThickness
  if (usableSpacing(spacing)) {
    m.sliceSpacingMm = spacing[0];
  } else if (tiles > 1) {
    m.warning = "Siemens mosaic without SpacingBetweenSlices or SliceThickness: its slices placed 1 mm apart";
  }
  return m;
}

std::vector<FrameHeader> mosaicTileFrames(const FrameHeader& image, const MosaicHeader& mosaic) {
  const MosaicLayout& l = mosaic.layout;
  const auto& o = image.orientation;
  const Vec3 row = unit({o[0], o[1], o[2]}), col = unit({o[3], o[4], o[5]});
  // Pixels from the mosaic's corner to the first tile's: half the difference of the sizes.
  const double alongRow = (l.tilesPerRow - 1) * l.tileColumns / 2.0 * image.pixelSpacingMm[1];
  const double alongColumn = (l.tilesPerRow - 1) * l.tileRows / 2.0 * image.pixelSpacingMm[0];
  std::vector<FrameHeader> tiles(size_t(l.tiles), image);
  for (int t = 0; t < l.tiles; ++t) {
    FrameHeader& f = tiles[size_t(t)];
    f.frameIndex = t;
    if (!image.hasGeometry) continue;
    const double step = t * mosaic.sliceSpacingMm;
    f.positionLps = image.positionLps + alongRow * row + alongColumn * col + step * mosaic.sliceDirection;
  }
  return tiles;
}

void scatterTiles(const void* mosaic, int columns, const MosaicLayout& layout, size_t voxelBytes,
                  const std::vector<SliceTarget>& tiles) {
  const auto* source = static_cast<const char*>(mosaic);
  const size_t rowBytes = size_t(layout.tileColumns) * voxelBytes;
  for (const SliceTarget& target : tiles) {
    const int tileRow = target.frame / layout.tilesPerRow, tileColumn = target.frame % layout.tilesPerRow;
    auto* slice = static_cast<char*>(target.slice);
    for (int j = 0; j < layout.tileRows; ++j) {
      const size_t from = (size_t(tileRow) * size_t(layout.tileRows) + size_t(j)) * size_t(columns) +
                          size_t(tileColumn) * size_t(layout.tileColumns);
      std::memcpy(slice + size_t(j) * rowBytes, source + from * voxelBytes, rowBytes);
    }
  }
}

}  // namespace io::detail
