#include "tests/support/file_text.h"

#include <fstream>
#include <iterator>

namespace testsupport {

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace testsupport
