// io/rle_decode against independent truths: the PackBits example of Apple's Technical Note
// TN1023 (the scheme DICOM's RLE uses, PS3.5 G.3.1), frames built here byte by byte from the
// RLE header layout of PS3.5 G.5, and damaged streams that must throw, never read outside.
#include "io/rle_decode.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace {

using Bytes = std::vector<unsigned char>;

// An RLE frame: the 64-byte header (segment count, offsets), then the segments.
Bytes frame(const std::vector<Bytes>& segments) {
  Bytes out(64, 0);
  auto put32 = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) out[at + size_t(i)] = static_cast<unsigned char>(v >> (8 * i));
  };
  put32(0, uint32_t(segments.size()));
  for (size_t s = 0; s < segments.size(); ++s) {
    put32(4 + 4 * s, uint32_t(out.size()));
    out.insert(out.end(), segments[s].begin(), segments[s].end());
  }
  return out;
}

Bytes decode(const Bytes& f, size_t pixels, int bytesPerSample) {
  Bytes out(pixels * size_t(bytesPerSample), 0xee);
  io::detail::decodeRleFrame(f.data(), f.size(), pixels, bytesPerSample, out.data());
  return out;
}

TEST(RleDecode, PackBitsExampleOfTn1023) {
  const Bytes packed = {0xFE, 0xAA, 0x02, 0x80, 0x00, 0x2A, 0xFD, 0xAA, 0x03, 0x80, 0x00, 0x2A, 0x22, 0xF7, 0xAA};
  const Bytes expected = {0xAA, 0xAA, 0xAA, 0x80, 0x00, 0x2A, 0xAA, 0xAA, 0xAA, 0xAA, 0x80, 0x00,
                          0x2A, 0x22, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA};
  EXPECT_EQ(decode(frame({packed}), expected.size(), 1), expected);
}

TEST(RleDecode, SixteenBitSamplesComeFromTheHighThenTheLowBytePlane) {
  // Samples 0x1234, 0x12ff, 0xfe01: the high bytes 12 12 fe, the low bytes 34 ff 01. The
  // high plane as a repeat run and a literal, the low plane as one literal run, a no-op (-128)
  // and a pad byte, as encoders write them.
  const Bytes high = {0xFF, 0x12, 0x00, 0xFE};
  const Bytes low = {0x02, 0x34, 0xFF, 0x01, 0x80, 0x00};
  const Bytes out = decode(frame({high, low}), 3, 2);
  const Bytes littleEndian = {0x34, 0x12, 0xFF, 0x12, 0x01, 0xFE};
  EXPECT_EQ(out, littleEndian);
}

TEST(RleDecode, ThirtyTwoBitSamplesUseFourPlanes) {
  const Bytes out = decode(frame({{0x00, 0x01}, {0x00, 0x02}, {0x00, 0x03}, {0x00, 0x04}}), 1, 4);
  EXPECT_EQ(out, (Bytes{0x04, 0x03, 0x02, 0x01}));
}

TEST(RleDecode, DamagedFramesThrow) {
  // A segment count that does not match the sample size.
  EXPECT_THROW(decode(frame({{0x00, 0x01}}), 1, 2), std::runtime_error);
  // A segment that runs out before the frame is full.
  EXPECT_THROW(decode(frame({{0x01, 0x05, 0x06}}), 3, 1), std::runtime_error);
  // A literal run longer than what is left of its segment.
  EXPECT_THROW(decode(frame({{0x05, 0x01}}), 6, 1), std::runtime_error);
  // A repeat run with no byte to repeat.
  EXPECT_THROW(decode(frame({{0xFE}}), 3, 1), std::runtime_error);
  // An offset past the end of the frame.
  Bytes bad = frame({{0x00, 0x01}});
  bad[4] = 0xFF;
  EXPECT_THROW(decode(bad, 1, 1), std::runtime_error);
  // Shorter than its header.
  EXPECT_THROW(decode(Bytes(20, 0), 1, 1), std::runtime_error);
}

// Encapsulated pixel data: item (FFFE,E000) length, ..., sequence delimiter (FFFE,E0DD).
Bytes item(uint16_t element, const Bytes& value) {
  Bytes out = {0xFE, 0xFF, static_cast<unsigned char>(element), static_cast<unsigned char>(element >> 8)};
  const uint32_t n = uint32_t(value.size());
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(n >> (8 * i)));
  out.insert(out.end(), value.begin(), value.end());
  return out;
}

TEST(RleFragments, SkipsTheOffsetTableAndStopsAtTheDelimiter) {
  Bytes value = item(0xE000, {0, 0, 0, 0});
  for (const Bytes& f : {Bytes{1, 2}, Bytes{3, 4, 5, 6}}) {
    const Bytes i = item(0xE000, f);
    value.insert(value.end(), i.begin(), i.end());
  }
  const Bytes end = item(0xE0DD, {});
  value.insert(value.end(), end.begin(), end.end());
  value.push_back(0x99);  // bytes after the delimiter are not pixel data
  const auto fragments = io::detail::rleFragments(value.data(), value.size());
  ASSERT_EQ(fragments.size(), 2u);
  EXPECT_EQ(Bytes(fragments[0].first, fragments[0].first + fragments[0].second), (Bytes{1, 2}));
  EXPECT_EQ(Bytes(fragments[1].first, fragments[1].first + fragments[1].second), (Bytes{3, 4, 5, 6}));
}

TEST(RleFragments, DamagedItemStructuresThrow) {
  const Bytes table = item(0xE000, {});
  Bytes tooLong = table;
  const Bytes f = item(0xE000, {1, 2, 3});
  tooLong.insert(tooLong.end(), f.begin(), f.end() - 1);  // the fragment claims one byte more than there is
  EXPECT_THROW(io::detail::rleFragments(tooLong.data(), tooLong.size()), std::runtime_error);
  EXPECT_THROW(io::detail::rleFragments(table.data(), table.size()), std::runtime_error);  // no delimiter
  Bytes notItem = table;
  notItem[0] = 0x08;
  EXPECT_THROW(io::detail::rleFragments(notItem.data(), notItem.size()), std::runtime_error);
}

}  // namespace
