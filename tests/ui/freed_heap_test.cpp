// ui::returnFreedHeap (ui/freed_heap.h) alone: heap pages freed in the middle of the heap (a
// block still in use above them, so glibc's own trim of the heap's top cannot return them) stay
// resident until it is called, and afterwards most of them are back with the system.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

#include "ui/freed_heap.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SIGHTLINE_OWN_ALLOCATOR 1  // the sanitizer's allocator, not glibc's heap, serves malloc
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SIGHTLINE_OWN_ALLOCATOR 1
#endif
#endif

namespace {

double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

void keep(void* p) { asm volatile("" : : "r"(p) : "memory"); }  // the allocation is not optimised away

TEST(FreedHeap, FreedPagesBelowALiveBlockGoBack) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "returnFreedHeap is a no-op where the C library is not glibc";
#elif defined(SIGHTLINE_OWN_ALLOCATOR)
  GTEST_SKIP() << "under a sanitizer malloc is the sanitizer's, not glibc's heap";
#else
  // 64 KiB blocks: under glibc's mmap threshold, so they come from the heap, not own mappings.
  constexpr size_t kBlock = 64 * 1024, kBlocks = 512;  // 32 MiB
  std::vector<void*> blocks;
  for (size_t i = 0; i < kBlocks; ++i) {
    blocks.push_back(std::malloc(kBlock));
    std::memset(blocks.back(), 0x5a, kBlock);  // touched: resident
    keep(blocks.back());
  }
  void* above = std::malloc(kBlock);  // live, above the freed ones
  std::memset(above, 1, kBlock);
  keep(above);
  for (void* b : blocks) std::free(b);
  const double freedResident = residentMiB();
  ui::returnFreedHeap();
  const double after = residentMiB();
  std::free(above);
  const double freedMiB = double(kBlock * kBlocks) / (1024.0 * 1024.0);
  EXPECT_GT(freedResident - after, 0.75 * freedMiB) << "resident " << freedResident << " MiB after the frees, " << after
                                                     << " MiB after returnFreedHeap; " << freedMiB << " MiB were freed";
#endif
}

}  // namespace
