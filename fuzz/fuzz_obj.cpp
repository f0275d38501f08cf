// libFuzzer target: any bytes as an OBJ file. lucerna::Error is the expected way to reject input; anything else
// (a crash, a sanitizer report, another exception escaping) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "assets/obj_loader.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // mtllib statements resolve against the fixtures, so seeds like cube.obj also exercise their MTL files.
    static const std::filesystem::path base = lucerna::assets_dir() / "obj_fixtures";
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const lucerna::MeshData mesh = lucerna::load_obj_from_string(text, "fuzz.obj", base);
        // Whatever loads must be consistent.
        for (std::uint32_t i : mesh.indices)
            if (i >= mesh.vertices.size()) __builtin_trap();
        std::uint32_t next = 0;  // sets are contiguous and cover every index
        for (const lucerna::MaterialSet& set : mesh.sets) {
            if (set.material >= mesh.materials.size() || set.first_index != next || set.index_count % 3)
                __builtin_trap();
            next += set.index_count;
        }
        if (next != mesh.indices.size()) __builtin_trap();
    } catch (const lucerna::Error&) {
    }
    return 0;
}
