// Reads a written file back with GDCM directly (not through io/), for the round-trip tests.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/dicom_tags.h"

namespace phantom::test {

// Attributes by tag (group << 16 | element) as trimmed strings; binary values are raw bytes.
using Attributes = std::vector<std::pair<uint32_t, std::string>>;

std::string text(const Attributes& a, const core::DicomTag& tag);  // "" when absent
std::vector<double> decimals(const Attributes& a, const core::DicomTag& tag);

struct ReadSlice {
  std::string transferSyntaxUid;
  int columns = 0, rows = 0, frames = 1;
  int bitsAllocated = 0, bitsStored = 0, highBit = 0, pixelRepresentation = 0;
  std::vector<int32_t> storedValues;  // every frame; low BitsStored bits, sign-extended if signed
  Attributes attributes;              // top level, outside sequences
  Attributes shared;                  // enhanced: everything inside the shared functional groups
  std::vector<Attributes> perFrame;   // enhanced: everything inside each frame's groups

  std::string text(const core::DicomTag& tag) const { return test::text(attributes, tag); }
  std::vector<double> decimals(const core::DicomTag& tag) const { return test::decimals(attributes, tag); }
};

// Throws std::runtime_error when GDCM cannot read or decode the file.
ReadSlice readSlice(const std::string& path);

}  // namespace phantom::test
