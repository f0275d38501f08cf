// libFuzzer target: any bytes as an OBJ file, loaded by us and by tinyobjloader (the oracle); a mismatch outside the
// deliberate differences listed in tests/support/obj_oracle.hpp is a bug and traps.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "assets/obj_loader.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"
#include "support/obj_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path base = lucerna::assets_dir() / "obj_fixtures";
    const std::string text(reinterpret_cast<const char*>(data), size);
    lucerna::MeshData mesh;
    try {
        mesh = lucerna::load_obj_from_string(text, "fuzz.obj", base);
    } catch (const lucerna::Error&) {
        return 0;  // nothing to draw: tinyobjloader's result is not compared
    }
    const lucerna::test::OracleComparison c = lucerna::test::compare_with_tinyobj(text, base, mesh);
    if (!c.mismatches.empty()) {
        for (const auto& m : c.mismatches) std::fprintf(stderr, "mismatch: %s\n", m.c_str());
        __builtin_trap();
    }
    return 0;
}
