// The allocator behind Volume's voxel vectors. A 150 MiB series in 4 KiB pages costs ~38,000
// page faults when the buffer is first written; on the VMs we measured each costs ~15 us, so
// faulting the buffer in took longer (0.6 s) than reading every file. Large buffers are
// therefore mapped 2 MiB-aligned and marked for transparent huge pages (MADV_HUGEPAGE) as far
// as free 2 MiB blocks reach (so the kernel never compacts memory for them), and faulted in on
// every core at once before they are written (docs/performance.md, "Loading"). Small buffers
// use operator new, cleared. Either way a new buffer reads as zeros, which is what
// value-initialised elements are; only a vector shrunk and grown again within its capacity
// would see old values in its new tail, and voxel vectors are sized once.
#pragma once
#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace io {

namespace detail {
void* allocateVoxelBytes(std::size_t bytes);
void freeVoxelBytes(void* p, std::size_t bytes) noexcept;
}  // namespace detail

template <class T>
struct VoxelAllocator {
  using value_type = T;
  VoxelAllocator() noexcept = default;
  template <class U>
  VoxelAllocator(const VoxelAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(detail::allocateVoxelBytes(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { detail::freeVoxelBytes(p, n * sizeof(T)); }
  // resize() would otherwise write zeros over the whole buffer, one more pass over hundreds of
  // MiB that the decoder then overwrites: the memory already reads as zeros (fresh anonymous
  // pages, or cleared small blocks), so value-initialisation leaves it alone.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const VoxelAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const VoxelAllocator<U>&) const noexcept { return false; }
};

template <class T>
using VoxelVector = std::vector<T, VoxelAllocator<T>>;

}  // namespace io
