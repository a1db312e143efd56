// Structural checks on a file before GDCM parses it. The system GDCM is built with
// assertions on, and several of them (file meta group cut short, damaged "DICM" prefix,
// bogus meta elements) abort the whole process instead of failing the read.
#pragma once
#include <string>

namespace io::detail {

// True when GDCM may safely parse `path`: either a Part 10 file whose file meta group
// (explicit VR little endian, group 0002) is well formed and fits in the file, or a bare
// data set starting with a group 0008 element. Otherwise false, with the reason in `why`.
// wholeFile: also walk PixelData (its fragments) and what follows it, as GDCM does when it
// decodes a compressed or big endian file; by default the walk stops at PixelData.
bool passesPreflight(const std::string& path, std::string& why, bool wholeFile = false);

}  // namespace io::detail
