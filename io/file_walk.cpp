#include "io/file_walk.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <system_error>
#include <utility>

namespace io::detail {
namespace {

namespace fs = std::filesystem;
using FileId = std::pair<dev_t, ino_t>;

void walk(const fs::path& dir, std::set<FileId>& seenDirs, std::set<FileId>& seenFiles, FileList& out) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !seenDirs.insert({st.st_dev, st.st_ino}).second) return;
  std::error_code ec;
  fs::directory_iterator it(dir, ec), end;
  if (ec) {
    out.warnings.push_back("skipped unreadable folder '" + dir.string() + "': " + ec.message());
    return;
  }
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    const fs::path p = it->path();
    if (::stat(p.c_str(), &st) != 0) continue;  // dangling link
    if (S_ISDIR(st.st_mode)) {
      walk(p, seenDirs, seenFiles, out);
    } else if (S_ISREG(st.st_mode) && seenFiles.insert({st.st_dev, st.st_ino}).second) {
      out.files.push_back(p.string());
    }
  }
  if (ec) out.warnings.push_back("stopped listing folder '" + dir.string() + "': " + ec.message());
}

}  // namespace

FileList listFiles(const std::string& root) {
  FileList out;
  std::set<FileId> seenDirs, seenFiles;
  walk(fs::path(root), seenDirs, seenFiles, out);
  std::sort(out.files.begin(), out.files.end());
  return out;
}

}  // namespace io::detail
