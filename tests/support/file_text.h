// A whole file as a string, for tests that compare what a program wrote.
#pragma once
#include <string>

namespace testsupport {

// The bytes of the file at `path`; empty when it cannot be read.
std::string fileText(const std::string& path);

}  // namespace testsupport
