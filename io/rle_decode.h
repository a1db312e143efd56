// DICOM RLE Lossless (PS3.5 Annex G), decoded in process. GDCM's RLE codec took ~24 ms per
// 512 x 512 16-bit slice here (7x dcm2niix on a 300-slice CT, docs/performance.md); this one
// decodes each byte plane straight into its place in the frame. Everything it reads is
// bounds-checked: damaged streams throw, they never read or write outside their buffers.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace io::detail {

// The fragments of encapsulated pixel data: `value` starts at the first item (the basic
// offset table) and runs to the end of the file or the sequence delimiter. One fragment per
// frame is what RLE requires (PS3.5 A.4.2). Throws on a damaged item structure.
std::vector<std::pair<const unsigned char*, size_t>> rleFragments(const unsigned char* value, size_t size);

// Decodes one RLE frame of `pixels` samples of `bytesPerSample` bytes (1, 2 or 4; one sample per
// pixel) into `out` as little-endian samples (pixels * bytesPerSample bytes). Throws with the
// reason when the fragment is damaged (segment count, offsets, a segment that runs short).
void decodeRleFrame(const unsigned char* fragment, size_t size, size_t pixels, int bytesPerSample, unsigned char* out);

}  // namespace io::detail
