// Structural checks on a file before GDCM parses it. The system GDCM is built with
// assertions on, and several of them (file meta group cut short, damaged "DICM" prefix,
// bogus meta elements) abort the whole process instead of failing the read.
#pragma once
#include <string>

namespace io::detail {

// The first bytes of a file as the header walk read them (pread, in blocks), kept so that
// GDCM parses the header from memory instead of reading the file again element by element.
struct FileHead {
  std::string bytes;       // the file from offset 0 (a prefix of it)
  uint64_t pixelData = 0;  // where the top-level PixelData value starts; 0: no PixelData
  uint64_t fileSize = 0;
  // True when bytes hold everything up to the PixelData value, so GDCM can parse from them.
  bool holdsHeader() const { return pixelData > 0 && bytes.size() >= pixelData; }
};

// True when GDCM may safely parse `path`: either a Part 10 file whose file meta group
// (explicit VR little endian, group 0002) is well formed and fits in the file, or a bare
// data set starting with a group 0008 element. Otherwise false, with the reason in `why`.
// wholeFile: also walk PixelData (its fragments) and what follows it, as GDCM does when it
// decodes a compressed or big endian file; by default the walk stops at PixelData and, with
// `head`, hands over what it read.
bool passesPreflight(const std::string& path, std::string& why, bool wholeFile = false, FileHead* head = nullptr);

}  // namespace io::detail
