// Lists the files under a folder, following symbolic links without looping.
#pragma once
#include <string>
#include <vector>

namespace io::detail {

struct FileList {
  std::vector<std::string> files;     // sorted, regular files only
  std::vector<std::string> warnings;  // folders that could not be read
};

// Recursive listing of `root` (a folder). A folder reached twice (a symlink loop or two
// links to one folder) is listed once.
FileList listFiles(const std::string& root);

}  // namespace io::detail
