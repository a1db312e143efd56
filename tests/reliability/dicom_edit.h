// Rewrites DICOM files the way broken scanners and archives do: wrong VRs, missing or
// absurd tags. Each call reads the file with GDCM, edits its data set and writes it back.
#pragma once
#include <cstdint>
#include <string>

#include "core/dicom_tags.h"

namespace reliability {

using core::DicomTag;

// Sets `tag` to `value` with the given two-letter VR (string VRs are padded to even length;
// "US" and "FD" values are parsed as numbers, backslash-separated, and stored binary).
void setElement(const std::string& path, DicomTag tag, const std::string& vr, const std::string& value);
void removeElement(const std::string& path, DicomTag tag);

// Byte offset of the PixelData value in a native (uncompressed) file; throws if absent.
uint64_t pixelDataOffset(const std::string& path);

// Overwrites the declared length of the PixelData element (explicit VR, either byte order)
// without changing the bytes that follow: a file that claims far more than it holds.
void setPixelDataLength(const std::string& path, uint32_t length);

// Inserts 12 stray bytes before the start-of-scan marker of the JPEG stream in an
// encapsulated file's first fragment (fixing the fragment's length): GDCM's JPEG16 codec
// reaches assert(0) on such a stream, which first aborted the loader (found by the fuzzer).
void insertStrayBytesBeforeJpegScan(const std::string& path);

}  // namespace reliability
