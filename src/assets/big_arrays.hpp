#pragma once
// Large arrays filled once while loading (parsed numbers, face corners, vertices): asking for transparent huge pages
// turns tens of thousands of 4 KiB page faults into a few dozen 2 MiB ones. Only advice: without THP nothing changes.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lucerna {

// Advises the whole 2 MiB pages inside the vector's capacity (call after reserve, before filling).
template <typename T>
void advise_huge_pages(std::vector<T>& v) {
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t end = begin + v.capacity() * sizeof(T);
    const std::uintptr_t a = (begin + kHuge - 1) & ~(kHuge - 1), b = end & ~(kHuge - 1);
    if (b > a) madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
}

}  // namespace lucerna
