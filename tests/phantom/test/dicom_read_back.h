// Reads a written slice back with GDCM directly (not through io/), for the round-trip tests.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace phantom::test {

struct ReadSlice {
  std::string transferSyntaxUid;
  int columns = 0, rows = 0, bitsAllocated = 0, bitsStored = 0, highBit = 0, pixelRepresentation = 0;
  std::string photometric;
  std::vector<int32_t> storedValues;  // low BitsStored bits, sign-extended when signed
  // Header attributes by tag, as trimmed strings ("" when absent).
  std::string text(uint16_t group, uint16_t element) const;
  std::vector<double> decimals(uint16_t group, uint16_t element) const;
  std::vector<std::pair<uint32_t, std::string>> attributes;
};

// Throws std::runtime_error when GDCM cannot read or decode the file.
ReadSlice readSlice(const std::string& path);

}  // namespace phantom::test
