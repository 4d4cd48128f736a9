// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/huge_pages.h"

#include <sys/mman.h>

#include <cstdint>

namespace tensorcal::hugepages {

namespace {
constexpr std::size_t kHuge = std::size_t(2) << 20;
}

void advise(void* p, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
    const auto first = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t begin = (first + kHuge - 1) & ~std::uintptr_t(kHuge - 1);
    const std::uintptr_t end = (first + bytes) & ~std::uintptr_t(kHuge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

Bytes allocate(std::size_t bytes) {
    if (bytes < kHuge) return Bytes(static_cast<char*>(std::malloc(bytes ? bytes : 1)));
    // aligned_alloc wants a multiple of the alignment; the last page is advised as a whole.
    const std::size_t rounded = (bytes + kHuge - 1) & ~(kHuge - 1);
    if (rounded < bytes) return Bytes();
    Bytes out(static_cast<char*>(std::aligned_alloc(kHuge, rounded)));
    if (out) advise(out.get(), rounded);
    return out;
}

}  // namespace tensorcal::hugepages
