// The counting operator new/delete (counting_new.hpp).
#include "common/counting_new.hpp"

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<long long> gLiveBytes{0};
std::atomic<long long> gPeakBytes{0};
std::atomic<bool> gTrackPeak{false};

void* counted(void* p) {
  if (!p) throw std::bad_alloc();
  const long long live = gLiveBytes.fetch_add(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed) +
                         static_cast<long long>(malloc_usable_size(p));
  if (gTrackPeak.load(std::memory_order_relaxed)) {
    long long peak = gPeakBytes.load(std::memory_order_relaxed);
    while (live > peak && !gPeakBytes.compare_exchange_weak(peak, live, std::memory_order_relaxed)) {
    }
  }
  return p;
}
void uncounted(void* p) noexcept {
  if (!p) return;
  gLiveBytes.fetch_sub(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed);
  std::free(p);
}
void* alignedAlloc(std::size_t n, std::align_val_t a) {
  const std::size_t al = std::max(static_cast<std::size_t>(a), sizeof(void*));
  void* p = nullptr;
  if (posix_memalign(&p, al, n ? n : 1) != 0) p = nullptr;
  return counted(p);
}

}  // namespace

void* operator new(std::size_t n) { return counted(std::malloc(n ? n : 1)); }
void* operator new[](std::size_t n) { return counted(std::malloc(n ? n : 1)); }
void* operator new(std::size_t n, std::align_val_t a) { return alignedAlloc(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return alignedAlloc(n, a); }
// The nothrow forms too (std::stable_sort's buffer): otherwise the runtime's (ASan's) would allocate what ours frees.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted(std::malloc(n ? n : 1));
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  try {
    return alignedAlloc(n, a);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t& t) noexcept { return operator new(n, a, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { uncounted(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { uncounted(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { uncounted(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { uncounted(p); }
void operator delete(void* p) noexcept { uncounted(p); }
void operator delete[](void* p) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t) noexcept { uncounted(p); }
void operator delete(void* p, std::align_val_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::align_val_t) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { uncounted(p); }

namespace orogen::testing {

long long peakBytesDuring(const std::function<void()>& fn) {
  const long long before = gLiveBytes.load();
  gPeakBytes.store(before);
  gTrackPeak.store(true);
  fn();
  gTrackPeak.store(false);
  return gPeakBytes.load() - before;
}

}  // namespace orogen::testing
