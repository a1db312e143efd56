// The broken-input corpus: every kind of damaged or hostile folder a user may point
// Sightline at, generated on the fly from small phantom series (nothing binary is committed).
#pragma once
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "phantom/dicom_writer.h"

namespace reliability {

// What a correct program does with a case. Error: non-zero exit and an "error: " line on
// stderr matching `message`. Warning: exit 0 and a listed warning matching `message`.
// Loads: exit 0 (the damage is harmless), `message` unused.
enum class Expect { Error, Warning, Loads };

struct BrokenCase {
  std::string name;
  // Creates the case inside the empty folder `dir` and returns the path to open.
  std::function<std::string(const std::string& dir)> build;
  Expect expect;
  std::string message;  // ECMAScript regex, case-insensitive
};
// gtest prints a parameter into the test's name as ctest lists it: the name, not its bytes.
inline void PrintTo(const BrokenCase& c, std::ostream* os) { *os << c.name; }

const std::vector<BrokenCase>& brokenCases();

// A valid 16x16x8 CT series (1.5 x 1.5 x 2 mm, a bright ball in air) written to dir.
phantom::SeriesTruth writeSmallSeries(const std::string& dir, phantom::SeriesOptions options = {});

// A ray (LPS mm) through the small series' ball, as sightline-cli pick's "--ray" arguments.
std::vector<std::string> rayThroughSmallSeries();

}  // namespace reliability
