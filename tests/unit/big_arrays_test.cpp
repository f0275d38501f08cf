// The loader's huge-page arrays: storage that behaves like operator new's (aligned, zeroed where promised, freed),
// and, in the sanitizer build, accesses past the end reported as for any heap array: the allocator that ships is the
// one ASan and the fuzzers exercise.
#include "assets/big_arrays.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

namespace lucerna {
namespace {

constexpr std::size_t kMapped = (std::size_t(3) << 20) / sizeof(std::uint32_t);  // 3 MiB: a mapping of its own
constexpr std::size_t kSmall = 1000;                                             // operator new

TEST(BigArrays, HugeVectorHoldsWhatIsWritten) {
    for (const std::size_t n : {kSmall, kMapped}) {
        HugeVector<std::uint32_t> v;
        reserve_huge(v, n);
        v.resize(n);
        std::iota(v.begin(), v.end(), 7u);
        EXPECT_EQ(v.front(), 7u);
        EXPECT_EQ(v.back(), 7u + std::uint32_t(n) - 1);
        if (n == kMapped) {
            EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % detail::kHugePage, 0u);
        }
        v.push_back(1);  // regrows into a second mapping, copying the first
        EXPECT_EQ(v[n - 1], 7u + std::uint32_t(n) - 1);
    }
}

TEST(BigArrays, ZeroedArrayIsZero) {
    for (const std::size_t n : {kSmall, kMapped}) {
        const ZeroedArray<std::uint32_t> a(n);
        std::uint64_t sum = 0;
        for (std::size_t i = 0; i < n; ++i) sum += a[i];
        EXPECT_EQ(sum, 0u);
        a[n - 1] = 5;
        EXPECT_EQ(a[n - 1], 5u);
    }
}

TEST(BigArrays, PlainVectorReserveKeepsItsContents) {
    std::vector<float> v = {1.0f, 2.0f};
    reserve_huge(v, kMapped, kMapped);
    ASSERT_GE(v.capacity(), kMapped);
    EXPECT_EQ(v[1], 2.0f);
}

#ifdef LUCERNA_ASAN
// A read just past the end of a mapped array, and one a page further, are AddressSanitizer reports.
TEST(BigArraysDeathTest, ReadPastTheEndIsReported) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const ZeroedArray<std::uint32_t> a(kMapped);
    volatile const std::uint32_t* p = a.get();
    EXPECT_DEATH((void)p[kMapped], "AddressSanitizer");
    HugeVector<std::uint32_t> v(kMapped);
    volatile const std::uint32_t* q = v.data();
    EXPECT_DEATH((void)q[kMapped + 1000], "AddressSanitizer");
}
#endif

}  // namespace
}  // namespace lucerna
