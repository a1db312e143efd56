// What a DICOM UID may be (PS3.5 9.1): at most 64 characters, digits and dots, components
// that are not empty. Values that must be UIDs (from files, QIDO-RS JSON, C-FIND answers)
// are checked with this before they are used or shown as UIDs. Standard library only.
#pragma once
#include <string>

namespace core {

inline bool isValidDicomUid(const std::string& uid) {
  if (uid.empty() || uid.size() > 64 || uid.front() == '.' || uid.back() == '.') return false;
  for (size_t i = 0; i < uid.size(); ++i) {
    const char c = uid[i];
    if (c == '.') {
      if (uid[i + 1] == '.') return false;  // i + 1 < size: the last character is not a dot
    } else if (c < '0' || c > '9') {
      return false;
    }
  }
  return true;
}

}  // namespace core
