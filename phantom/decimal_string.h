// DICOM Decimal String (DS) values: at most 16 characters, so the value a file encodes
// may differ from the double it was made from. Ground truth is always the decoded value.
#pragma once
#include <string>
#include <vector>

namespace phantom {

// The shortest decimal (at most 16 characters) that reads back as `value`, or else the
// closest one that fits. Never uses a leading '+' or trailing spaces.
std::string formatDecimalString(double value);

// The double a reader gets from formatDecimalString(value).
double encodedDecimal(double value);

// "a\b\c" from several values (a multi-valued DS).
std::string joinDecimalStrings(const std::vector<double>& values);

}  // namespace phantom
