// A file that is either whole or absent: a writer fills PATH.part, and only a complete part
// is renamed over PATH. On any failure the part is removed and the error names PATH, so a
// full disk, an unwritable folder or a throw halfway never leaves a partial file behind.
#pragma once
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace core {

inline std::filesystem::path partFileOf(const std::string& path) { return path + ".part"; }

// The last step alone, for writers that make the part file themselves (DCMTK's saveFile).
inline void commitPartFile(const std::string& path) {
  const std::filesystem::path partial = partFileOf(path);
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(partial, ec);
    throw std::runtime_error(path + ": cannot write (" + why + ")");
  }
}

inline void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path partial = partFileOf(path);
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
    try {
      write(out);
      out.close();
    } catch (...) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw;
    }
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw std::runtime_error(path + ": writing failed");
    }
  }
  commitPartFile(path);
}

}  // namespace core
