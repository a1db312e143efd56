// Writing a reformatted image as NRRD (teem's format: a text header, then raw little-endian
// float32), with the pixel spacing; 3D Slicer, ITK and teem read it.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "reformat/image.h"

namespace reformat {

// Writes into a temporary file beside path and renames it, so a failed write leaves no
// partial file. keyValues become NRRD "key:=value" lines (no newlines allowed in them).
// Throws std::runtime_error naming the file when it cannot be written.
void writeNrrd(const std::string& path, const Image& image,
               const std::vector<std::pair<std::string, std::string>>& keyValues = {});

}  // namespace reformat
