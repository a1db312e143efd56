#include "io/voxel_allocator.h"

#include <sys/mman.h>

#include <cstdint>

namespace io::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kMappedFrom = std::size_t(4) << 20;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kMapLargeBuffers = false;  // keep ASan's bounds checks on the voxel buffers
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kMapLargeBuffers = false;
#else
constexpr bool kMapLargeBuffers = true;
#endif
#else
constexpr bool kMapLargeBuffers = true;
#endif

bool mapped(std::size_t bytes) { return kMapLargeBuffers && bytes >= kMappedFrom; }
std::size_t roundUp(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

}  // namespace

void* allocateVoxelBytes(std::size_t bytes) {
  if (!mapped(bytes)) return ::operator new(bytes);
  if (bytes > SIZE_MAX - 2 * kHugePage) throw std::bad_alloc();
  // Over-map by one huge page, then trim both ends so the buffer starts on a 2 MiB boundary
  // (a huge page can only back an aligned 2 MiB range).
  const std::size_t length = roundUp(bytes), span = length + kHugePage;
  void* raw = ::mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
  if (aligned > start) ::munmap(raw, aligned - start);
  if (aligned + length < start + span) ::munmap(reinterpret_cast<void*>(aligned + length), start + span - aligned - length);
  void* buffer = reinterpret_cast<void*>(aligned);
  ::madvise(buffer, length, MADV_HUGEPAGE);  // advice only: 4 KiB pages still work without it
  return buffer;
}

void freeVoxelBytes(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (mapped(bytes)) {
    ::munmap(p, roundUp(bytes));
  } else {
    ::operator delete(p);
  }
}

}  // namespace io::detail
