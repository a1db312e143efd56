// Strict number parsing for command-line flags: the whole word must be a finite number.
#pragma once
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace cli {

inline double parseNumber(const std::string& flag, const std::string& word) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || end != word.c_str() + word.size() || errno == ERANGE || !std::isfinite(v))
    throw std::runtime_error(flag + " expects a number, got '" + word + "'");
  return v;
}

inline long parseCount(const std::string& flag, const std::string& word) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(word.c_str(), &end, 10);
  if (word.empty() || end != word.c_str() + word.size() || errno == ERANGE || v < 1)
    throw std::runtime_error(flag + " expects a positive whole number, got '" + word + "'");
  return v;
}

}  // namespace cli
