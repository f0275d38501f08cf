#pragma once
// Large arrays filled once while loading (parsed numbers, face corners, vertices, tangent sums). Page faults are dear
// (about 3 microseconds per 4 KiB page in a VM, and more when two threads fault pages of one process at once), so
// these arrays live on transparent huge pages: a few dozen 2 MiB faults instead of thousands of small ones.
//   - HugeVector: a std::vector whose storage is 2 MiB-aligned and advised for huge pages, every page of it (for the
//     loader's own arrays);
//   - reserve_huge: for a plain std::vector (the MeshData the loader returns): huge pages inside its capacity, the
//     partial 2 MiB at either end small pages, which it can fault in by one call;
//   - ZeroedArray: zero-filled, huge pages, faulted in up front by one call.
// Only advice: without THP nothing changes but the speed.
#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <vector>

// The same allocator in every build. Under AddressSanitizer (the sanitizer tests and the fuzzers) each mapping ends
// in at least one poisoned redzone, so that an access past the array's end is reported as it would be for operator new.
#if defined(__SANITIZE_ADDRESS__)
#define LUCERNA_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LUCERNA_ASAN 1
#endif
#endif
#ifdef LUCERNA_ASAN
#include <sanitizer/asan_interface.h>
#endif

namespace lucerna {

namespace detail {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

// The mappings end in at least this many poisoned bytes under AddressSanitizer.
#ifdef LUCERNA_ASAN
constexpr std::size_t kRedzone = 4096;
#else
constexpr std::size_t kRedzone = 0;
#endif

inline void advise_huge_range(const void* data, std::size_t bytes) {
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t a = (begin + kHugePage - 1) & ~std::uintptr_t(kHugePage - 1),
                         b = (begin + bytes) & ~std::uintptr_t(kHugePage - 1);
    if (b > a) madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
}

// Below this size the ordinary allocator: a mapping of its own (rounded up to 2 MiB) would cost more than it saves.
constexpr std::size_t kMinMappedBytes = std::size_t(1) << 20;

inline bool own_mapping(std::size_t bytes) {
    return bytes >= kMinMappedBytes;
}

// The mapping's length for `bytes` of array: whole huge pages, with room for the redzone.
inline std::size_t huge_length(std::size_t bytes) {
    return (bytes + kRedzone + kHugePage - 1) / kHugePage * kHugePage;
}

// A fresh, zero-filled mapping of huge_length(bytes) bytes starting on a 2 MiB boundary, advised for huge pages.
inline void* map_huge(std::size_t bytes) {
    const std::size_t length = huge_length(bytes);
    void* raw = mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto r = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t a = (r + kHugePage - 1) & ~std::uintptr_t(kHugePage - 1);
    if (a > r) munmap(raw, a - r);
    if (r + kHugePage > a) munmap(reinterpret_cast<void*>(a + length), r + kHugePage - a);
    madvise(reinterpret_cast<void*>(a), length, MADV_HUGEPAGE);
#ifdef LUCERNA_ASAN
    ASAN_POISON_MEMORY_REGION(reinterpret_cast<char*>(a) + bytes, length - bytes);
#endif
    return reinterpret_cast<void*>(a);
}

inline void unmap_huge(void* p, std::size_t bytes) {
#ifdef LUCERNA_ASAN
    ASAN_UNPOISON_MEMORY_REGION(p, huge_length(bytes));
#endif
    munmap(p, huge_length(bytes));
}

}  // namespace detail

// Huge-page storage for allocations of kMinMappedBytes and more (smaller ones come from operator new).
template <typename T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (!detail::own_mapping(bytes)) return static_cast<T*>(::operator new(bytes));
        return static_cast<T*>(detail::map_huge(bytes));
    }
    void deallocate(T* p, std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (!detail::own_mapping(bytes))
            ::operator delete(p);
        else
            detail::unmap_huge(p, bytes);
    }
    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const {
        return true;
    }
};

template <typename T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

// reserve() with huge pages advised for the new capacity, and the first `populate` elements' pages faulted in by one
// call (the small pages at the ends would otherwise fault one by one).
template <typename T>
void reserve_huge(std::vector<T>& v, std::size_t n, std::size_t populate = 0) {
    if (n <= v.capacity()) return;
    v.reserve(n);
    detail::advise_huge_range(v.data(), v.capacity() * sizeof(T));
#ifdef MADV_POPULATE_WRITE
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t page = 4096, a = begin & ~(page - 1), b = begin + std::min(populate, v.capacity()) * sizeof(T);
    if (b > a) madvise(reinterpret_cast<void*>(a), b - a, MADV_POPULATE_WRITE);
#endif
}

template <typename T>
void reserve_huge(HugeVector<T>& v, std::size_t n) {
    v.reserve(n);
}

// n zero-filled objects of a trivial type on fresh huge pages, faulted in up front by one call, so that the threads
// that fill the array do not take its page faults one by one.
template <typename T>
class ZeroedArray {
    static_assert(std::is_trivial_v<T>, "the pages come zero-filled from the kernel; no constructor runs");

public:
    explicit ZeroedArray(std::size_t n) : bytes_(std::max<std::size_t>(n, 1) * sizeof(T)) {
        if (!detail::own_mapping(bytes_)) {
            data_ = static_cast<T*>(std::calloc(1, bytes_));
            if (!data_) throw std::bad_alloc();
            return;
        }
        void* p = detail::map_huge(bytes_);
#ifdef MADV_POPULATE_WRITE
        madvise(p, detail::huge_length(bytes_), MADV_POPULATE_WRITE);  // fails before Linux 5.14: faults on first use
#endif
        data_ = static_cast<T*>(p);
    }
    ~ZeroedArray() {
        if (!data_) return;
        if (detail::own_mapping(bytes_))
            detail::unmap_huge(data_, bytes_);
        else
            std::free(data_);
    }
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
