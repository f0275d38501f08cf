#pragma once
// FNV-1a, 64 bits: a quick, stable hash of bytes (the bench's image hashes, the shadow cache's key). Not for
// anything an attacker chooses.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace lucerna {

struct Fnv1a {
    std::uint64_t value = 14695981039346656037ull;

    void add_bytes(const void* data, std::size_t size) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) value = (value ^ bytes[i]) * 1099511628211ull;
    }
    // The object's bytes as they are in memory (padding included: hash only types without any).
    template <typename T>
    void add(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        add_bytes(&v, sizeof v);
    }
};

}  // namespace lucerna
