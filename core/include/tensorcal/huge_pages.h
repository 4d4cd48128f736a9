// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Big buffers (a log's bytes, its samples) on transparent huge pages where Linux has them.
// Filling fresh memory costs a page fault per 4 KiB; on a virtual machine that fault is the
// reader's largest cost (measured: 200 MB filled in ~1 s on 4 KiB pages, ~20 ms on 2 MiB
// pages). Elsewhere these are plain allocations.
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <vector>

namespace tensorcal::hugepages {

// Asks for huge pages for the whole 2 MiB pages inside [p, p + bytes).
void advise(void* p, std::size_t bytes);

struct FreeDeleter {
    void operator()(char* p) const { std::free(p); }
};
using Bytes = std::unique_ptr<char[], FreeDeleter>;

// At least `bytes` (not zero-filled), 2 MiB aligned and advised when that large; null when
// out of memory.
Bytes allocate(std::size_t bytes);

// `n` value-initialised elements, on huge pages when that large (reserved and advised before
// they are touched).
template <typename T>
std::vector<T> vector(std::size_t n) {
    std::vector<T> v;
    v.reserve(n);
    advise(v.data(), n * sizeof(T));
    v.resize(n);
    return v;
}

}  // namespace tensorcal::hugepages
