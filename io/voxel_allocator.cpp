#include "io/voxel_allocator.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23  // Linux 5.14; older kernels answer EINVAL and pages are touched instead
#endif

namespace io::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kSmallPage = 4096;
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

// 2 MiB blocks the page allocator holds free right now (orders 9 and up, /proc/buddyinfo), so
// huge pages taken from them need no compaction. 0 when unknown.
std::size_t freeHugeBlocks() {
  std::ifstream in("/proc/buddyinfo");
  std::size_t blocks = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line.substr(std::min(line.size(), line.find("zone") + 4)));
    std::string zone;
    fields >> zone;
    if (zone == "DMA") continue;  // the 16 MiB ISA zone is reserved for its own users
    std::size_t count = 0;
    for (int order = 0; fields >> count; ++order)
      if (order >= 9) blocks += count << (order - 9);
  }
  return blocks;
}

// Faults the buffer in on every core before it is written: one MADV_POPULATE_WRITE per thread
// (no trap per page), else one write per page.
void prefault(char* buffer, std::size_t length) {
  const std::size_t threads = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t chunk = roundUp(length / threads + 1);
  auto fault = [&](std::size_t from) {
    const std::size_t to = std::min(length, from + chunk);
    if (::madvise(buffer + from, to - from, MADV_POPULATE_WRITE) == 0) return;
    for (std::size_t at = from; at < to; at += kSmallPage) buffer[at] = 0;
  };
  std::vector<std::thread> helpers;
  for (std::size_t from = chunk; from < length; from += chunk) helpers.emplace_back(fault, from);
  fault(0);
  for (std::thread& t : helpers) t.join();
}

}  // namespace

void* allocateVoxelBytes(std::size_t bytes) {
  if (!mapped(bytes)) return std::memset(::operator new(bytes), 0, bytes);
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
  char* buffer = reinterpret_cast<char*>(aligned);
  // Huge pages only as far as free 2 MiB blocks reach: beyond them the kernel would compact
  // memory on the spot (THP defrag "madvise"); the rest stays in 4 KiB pages.
  const std::size_t huge = std::min(length / kHugePage, freeHugeBlocks() * 3 / 4) * kHugePage;
  if (huge > 0) ::madvise(buffer, huge, MADV_HUGEPAGE);  // advice only: 4 KiB pages still work without it
  // The decoder children (io/isolated_decode.h) are forked while a volume is being filled and
  // never touch it; inherited, every page the loader then writes would be copied once (seen:
  // copy-on-write faults over the whole buffer on every compressed load).
  ::madvise(buffer, length, MADV_DONTFORK);
  prefault(buffer, length);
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
