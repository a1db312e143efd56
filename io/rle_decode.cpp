#include "io/rle_decode.h"

#include <cstring>
#include <stdexcept>

namespace io::detail {
namespace {

uint32_t le32(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
uint32_t le16(const unsigned char* p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8; }

[[noreturn]] void damaged(const std::string& why) { throw std::runtime_error("damaged RLE data: " + why); }

// PackBits (G.3.1) from [in, end) into every `stride`-th byte of out, `count` bytes in all.
void unpackSegment(const unsigned char* in, const unsigned char* end, unsigned char* out, size_t count, size_t stride) {
  size_t done = 0;
  while (done < count) {
    if (in >= end) damaged("a segment ends after " + std::to_string(done) + " of " + std::to_string(count) + " bytes");
    const int n = int(static_cast<signed char>(*in++));
    if (n >= 0) {  // n + 1 literal bytes
      const size_t run = size_t(n) + 1;
      if (size_t(end - in) < run) damaged("a literal run passes the end of its segment");
      const size_t take = std::min(run, count - done);
      for (size_t i = 0; i < take; ++i) out[(done + i) * stride] = in[i];
      in += run;
      done += take;
    } else if (n != -128) {  // one byte, 1 - n times
      if (in >= end) damaged("a repeat run passes the end of its segment");
      const unsigned char value = *in++;
      const size_t take = std::min(size_t(1 - n), count - done);
      for (size_t i = 0; i < take; ++i) out[(done + i) * stride] = value;
      done += take;
    }
  }
}

}  // namespace

std::vector<std::pair<const unsigned char*, size_t>> rleFragments(const unsigned char* value, size_t size) {
  std::vector<std::pair<const unsigned char*, size_t>> fragments;
  size_t at = 0;
  bool offsetTable = true;
  while (at + 8 <= size) {
    const uint32_t group = le16(value + at), element = le16(value + at + 2), length = le32(value + at + 4);
    if (group != 0xfffe) damaged("an encapsulated item is not an item");
    if (element == 0xe0dd) return fragments;  // sequence delimiter
    if (element != 0xe000) damaged("unexpected delimiter in encapsulated pixel data");
    at += 8;
    if (length == 0xffffffffu || length > size - at) damaged("a fragment is longer than the file");
    if (!offsetTable) fragments.emplace_back(value + at, length);
    offsetTable = false;
    at += length;
  }
  damaged("the pixel data has no sequence delimiter");
}

void decodeRleFrame(const unsigned char* fragment, size_t size, size_t pixels, int bytesPerSample, unsigned char* out) {
  if (bytesPerSample != 1 && bytesPerSample != 2 && bytesPerSample != 4) damaged("unsupported sample size");
  if (size < 64) damaged("the frame is shorter than its 64-byte header");
  const uint32_t segments = le32(fragment);
  if (segments != uint32_t(bytesPerSample)) {
    damaged(std::to_string(segments) + " segments for " + std::to_string(bytesPerSample) + "-byte samples");
  }
  for (uint32_t s = 0; s < segments; ++s) {
    const uint32_t from = le32(fragment + 4 + 4 * s);
    const uint32_t to = s + 1 < segments ? le32(fragment + 4 + 4 * (s + 1)) : uint32_t(size);
    if (from < 64 || from > to || to > size) damaged("segment offsets outside the frame");
    // Segment 0 holds the most significant bytes; samples are written little endian.
    unpackSegment(fragment + from, fragment + to, out + (bytesPerSample - 1 - int(s)), pixels, size_t(bytesPerSample));
  }
}

}  // namespace io::detail
