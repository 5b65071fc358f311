// Large buffers backed by transparent huge pages.
//
// A fresh buffer costs a page fault per 4 KiB on first touch; on a VM that is often 10-20 µs a fault, so a
// 4097² map of int32 (64 MiB) costs 0.2-0.3 s before any work is done, more than the work itself for the
// flow routing. Where the kernel offers transparent huge pages on request (Linux, THP "madvise" or
// "always"), a buffer advised with MADV_HUGEPAGE before it is touched faults once per 2 MiB instead.
// Elsewhere this is plain allocation.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace orogen {

inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;
inline constexpr std::size_t kHugePageMinBytes = std::size_t(4) << 20;  // smaller buffers: std::allocator

// madvise(MADV_HUGEPAGE) on the 2 MiB-aligned part of [p, p + bytes) (no-op off Linux). Call it before the
// memory is first written.
void adviseHugePages(void* p, std::size_t bytes);

// A std::allocator that puts buffers of kHugePageMinBytes or more on 2 MiB boundaries and advises huge pages.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePageMinBytes) return std::allocator<T>().allocate(n);
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    // The aligned global operator new (not aligned_alloc): a test's counting operator new sees these buffers
    // too (EvaluatorMemory.DeclaredScratchCoversWhatEachNodeAllocates).
    void* p = ::operator new(rounded, std::align_val_t(kHugePageBytes));
    adviseHugePages(p, rounded);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePageMinBytes) {
      std::allocator<T>().deallocate(p, n);
    } else {
      ::operator delete(p, std::align_val_t(kHugePageBytes));
    }
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

// The same allocator, but resize() and the count constructor leave trivial elements uninitialised (the
// memory is not written, so its pages are first touched by whoever fills them, in parallel). For buffers that
// are written whole before they are read; everything else uses HugeVector.
template <class T>
struct UninitHugePageAllocator : HugePageAllocator<T> {
  using HugePageAllocator<T>::HugePageAllocator;
  template <class U>
  struct rebind {
    using other = UninitHugePageAllocator<U>;
  };
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialisation: nothing for float
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace orogen
