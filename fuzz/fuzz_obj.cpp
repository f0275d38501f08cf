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
        if (mesh.material_sets.size() != mesh.material_set_ids.size()) __builtin_trap();
        for (std::uint32_t id : mesh.material_set_ids)
            if (id >= mesh.materials.size()) __builtin_trap();
        if (!mesh.material_sets.empty() && mesh.material_sets.back() != mesh.triangle_count()) __builtin_trap();
    } catch (const lucerna::Error&) {
    }
    return 0;
}
