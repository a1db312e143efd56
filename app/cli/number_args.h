// Command-line flags: the value after a flag, and strict numbers (the whole word must be a
// finite number).
#pragma once
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "picking/ray.h"

namespace cli {

// The word after the flag at args[i]; i ends on it. Every subcommand's flags read alike.
inline const std::string& flagValue(const std::vector<std::string>& args, std::size_t& i) {
  if (i + 1 >= args.size()) throw std::runtime_error(args[i] + " needs a value");
  return args[++i];
}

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

// `--ray OX OY OZ DX DY DZ` at args[i] (the flag itself): the ray in LPS mm; i ends on the
// last number. pick and segment read it alike.
inline picking::Ray parseRay(const std::vector<std::string>& args, std::size_t& i) {
  if (i + 6 >= args.size()) throw std::runtime_error("--ray needs six numbers: OX OY OZ DX DY DZ");
  picking::Ray ray;
  for (int c = 0; c < 3; ++c) ray.originLps[c] = parseNumber("--ray", args[++i]);
  for (int c = 0; c < 3; ++c) ray.direction[c] = parseNumber("--ray", args[++i]);
  if (!(ray.direction[0] != 0 || ray.direction[1] != 0 || ray.direction[2] != 0))
    throw std::runtime_error("--ray direction must not be zero");
  return ray;
}

}  // namespace cli
