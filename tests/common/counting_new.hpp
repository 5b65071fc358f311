// Counting operator new/delete for test binaries that measure what code allocates: linking counting_new.cpp
// replaces the binary's global operator new/delete with ones that count the bytes live (malloc_usable_size, so
// delete needs no size) and, while peakBytesDuring() runs, the most live at once. The flow graphs and other
// large buffers (HugePageAllocator) go through the aligned operator new, so they count too. Memory that C
// libraries malloc() themselves (libpng's rows, libtiff's strips) is not counted.
#pragma once

#include <functional>

namespace orogen::testing {

// The most bytes live at once while `fn` ran, beyond those live when it started.
long long peakBytesDuring(const std::function<void()>& fn);

}  // namespace orogen::testing
