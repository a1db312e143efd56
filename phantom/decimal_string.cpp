#include "phantom/decimal_string.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace phantom {

std::string formatDecimalString(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("DS value must be finite");
  if (value == 0) return "0";  // also turns -0 into "0"
  std::string best;
  char buffer[64];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    const std::string s = buffer;
    if (s.size() > 16) break;
    best = s;
    if (std::strtod(buffer, nullptr) == value) break;
  }
  if (best.empty()) throw std::invalid_argument("DS value does not fit in 16 characters");
  return best;
}

double encodedDecimal(double value) {
  return std::strtod(formatDecimalString(value).c_str(), nullptr);
}

std::string joinDecimalStrings(const std::vector<double>& values) {
  std::string s;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) s += '\\';
    s += formatDecimalString(values[i]);
  }
  return s;
}

}  // namespace phantom
