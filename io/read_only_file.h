// One open file for reading: closed on every path out, read with pread at any offset. Shared by
// the header walk and the pixel readers, which each used to open, size and loop by hand.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace io::detail {

class ReadOnlyFile {
 public:
  // O_NONBLOCK so that a FIFO among the files cannot hang the open; no effect on regular files.
  explicit ReadOnlyFile(const std::string& path);
  ~ReadOnlyFile();
  ReadOnlyFile(const ReadOnlyFile&) = delete;
  ReadOnlyFile& operator=(const ReadOnlyFile&) = delete;

  bool isOpen() const { return fd_ >= 0; }
  int openError() const { return error_; }  // errno of a failed open
  // A regular file's size; false for anything else (or when fstat fails).
  bool regularSize(uint64_t* size) const;
  // Reads up to n bytes at `at` (retrying interrupted and short reads); fewer only at the
  // end of the file or on an error.
  size_t readAt(uint64_t at, size_t n, void* out) const;

 private:
  int fd_ = -1;
  int error_ = 0;
};

}  // namespace io::detail
