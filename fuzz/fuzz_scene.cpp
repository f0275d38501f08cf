// libFuzzer target: any bytes as a scene .json (scene_loader: objects, materials, lights, camera). lucerna::Error is
// the expected way to reject input; anything else escaping (a crash, a sanitizer report, a JSON library exception)
// is a bug. The scene stands in the shared OBJ fixtures folder, so relative "obj" paths in the seeds (fuzz/corpus/
// scene) load real files; the asset cache is kept between inputs, so each OBJ, glTF and image is read once.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "scene/asset_cache.hpp"
#include "scene/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path path = lucerna::assets_dir() / "obj_fixtures" / "fuzz.json";
    static lucerna::AssetCache assets;
    try {
        const lucerna::Scene scene =
            lucerna::load_scene_json(std::string(reinterpret_cast<const char*>(data), size), path, assets);
        if (scene.objects.empty()) __builtin_trap();  // a loaded scene has something to draw
    } catch (const lucerna::Error&) {
    }
    return 0;
}
