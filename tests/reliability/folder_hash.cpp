#include "tests/reliability/folder_hash.h"

#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

namespace reliability {
namespace {

namespace fs = std::filesystem;

// FNV-1a 64: collisions do not matter here, only that any edit changes the digest.
std::string contentDigest(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  uint64_t h = 1469598103934665603ull, bytes = 0;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h = (h ^ uint8_t(buffer[i])) * 1099511628211ull;
    }
    bytes += uint64_t(in.gcount());
  }
  return std::to_string(bytes) + ":" + std::to_string(h);
}

}  // namespace

FolderFingerprint fingerprint(const std::string& root) {
  FolderFingerprint fp;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(root, ec))) return fp;
  fs::recursive_directory_iterator it(root, fs::directory_options::none, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    const std::string rel = fs::relative(p, root, ec).string();
    struct stat st {};
    ::lstat(p.c_str(), &st);
    const std::string mode = " mode " + std::to_string(st.st_mode);
    if (S_ISLNK(st.st_mode)) {
      fp[rel] = "link " + fs::read_symlink(p, ec).string();
    } else if (S_ISDIR(st.st_mode)) {
      fp[rel] = "folder" + mode;
    } else {
      fp[rel] = "file " + contentDigest(p) + mode;
    }
  }
  if (ec) fp["<walk error>"] = ec.message();
  return fp;
}

std::string differences(const FolderFingerprint& before, const FolderFingerprint& after) {
  std::string d;
  for (const auto& [path, digest] : before) {
    const auto it = after.find(path);
    if (it == after.end()) d += "removed " + path + "; ";
    else if (it->second != digest) d += "changed " + path + "; ";
  }
  for (const auto& [path, digest] : after)
    if (!before.count(path)) d += "added " + path + "; ";
  return d;
}

}  // namespace reliability
