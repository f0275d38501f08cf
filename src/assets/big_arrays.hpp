#pragma once
// Large arrays filled once while loading (parsed numbers, face corners, vertices, tangent sums). Page faults are dear
// (thousands of microseconds per megabyte of 4 KiB pages in a VM, and worse when two threads fault pages of one
// process at once), so these arrays ask for transparent huge pages: a few dozen 2 MiB faults instead of tens of
// thousands of small ones. Only advice: without THP nothing changes but the speed.
#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace lucerna {

namespace detail {

constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;

inline void advise_huge_range(const void* data, std::size_t bytes) {
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t a = (begin + kHugePage - 1) & ~(kHugePage - 1), b = (begin + bytes) & ~(kHugePage - 1);
    if (b > a) madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
}

}  // namespace detail

// Advises the whole 2 MiB pages inside the vector's capacity (call after reserve, before filling).
template <typename T>
void advise_huge_pages(std::vector<T>& v) {
    detail::advise_huge_range(v.data(), v.capacity() * sizeof(T));
}

// reserve() with huge pages advised for the new capacity.
template <typename T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
    if (n <= v.capacity()) return;
    v.reserve(n);
    advise_huge_pages(v);
}

// n zero-filled objects of a trivial type on fresh pages, faulted in up front by one call (huge pages where they fit),
// so that the threads that fill the array do not take its page faults one by one.
template <typename T>
class ZeroedArray {
    static_assert(std::is_trivial_v<T>, "the pages come zero-filled from the kernel; no constructor runs");

public:
    explicit ZeroedArray(std::size_t n) : bytes_(std::max<std::size_t>(n, 1) * sizeof(T)) {
        void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        detail::advise_huge_range(p, bytes_);
#ifdef MADV_POPULATE_WRITE
        madvise(p, bytes_, MADV_POPULATE_WRITE);  // fails on kernels before 5.14: the pages then fault on first use
#endif
        data_ = static_cast<T*>(p);
    }
    ~ZeroedArray() {
        if (data_) munmap(data_, bytes_);
    }
    ZeroedArray(ZeroedArray&& o) noexcept : data_(std::exchange(o.data_, nullptr)), bytes_(o.bytes_) {}
    ZeroedArray& operator=(ZeroedArray&&) = delete;
    ZeroedArray(const ZeroedArray&) = delete;
    ZeroedArray& operator=(const ZeroedArray&) = delete;

    T* get() const {
        return data_;
    }
    T& operator[](std::size_t i) const {
        return data_[i];
    }

private:
    T* data_ = nullptr;
    std::size_t bytes_;
};

}  // namespace lucerna
