// libFuzzer target: any bytes as an MTL file; lucerna::Error is the expected way to reject input.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "assets/mtl_parser.hpp"
#include "core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    lucerna::Diagnostics diagnostics;
    try {
        const auto materials = lucerna::parse_mtl(in, "fuzz.mtl", "/fuzz", diagnostics);
        for (const auto& m : materials)
            if (m.opacity < 0.0f || m.opacity > 1.0f) __builtin_trap();
    } catch (const lucerna::Error&) {
    }
    return 0;
}
