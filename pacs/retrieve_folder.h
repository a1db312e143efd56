// The folder a retrieve writes into. Each image is written under a temporary name and
// renamed to <SOPInstanceUID>.dcm only when complete, so a failed or cancelled retrieve
// leaves whole files under final names and nothing else; images already there are kept,
// so running the retrieve again completes the rest.
#pragma once
#include <functional>
#include <set>
#include <string>

namespace pacs {

class RetrieveFolder {
 public:
  // Creates `dir` if needed and removes temporary files an interrupted retrieve left.
  explicit RetrieveFolder(const std::string& dir);

  const std::string& dir() const { return dir_; }
  bool has(const std::string& sopInstanceUid) const { return present_.count(sopInstanceUid) > 0; }
  int count() const { return int(present_.size()); }

  // Writes one image: `write(tempPath)` creates the file, then it is renamed into place.
  // An image already present is left as it is (returns false). Throws std::runtime_error
  // when the UID is not a valid DICOM UID (it becomes a file name) or writing fails.
  bool add(const std::string& sopInstanceUid, const std::function<void(const std::string& tempPath)>& write);

  static bool isValidUid(const std::string& uid);

 private:
  std::string dir_;
  std::set<std::string> present_;
};

}  // namespace pacs
