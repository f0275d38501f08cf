#include "scene/scene_environment.hpp"

#include <map>
#include <memory>

#include "assets/hdr_image.hpp"
#include "scene/environment_source.hpp"

namespace lucerna {

namespace {

// Box-halves `map` (odd edges drop their last texel) until it is at most kMaxEnvironmentWidth wide.
FloatImage fit_width(FloatImage map) {
    while (map.width > kMaxEnvironmentWidth && map.height >= 2) {
        FloatImage half;
        half.width = map.width / 2;
        half.height = map.height / 2;
        half.rgb.resize(std::size_t(half.width) * half.height * 3);
        for (int y = 0; y < half.height; ++y)
            for (int x = 0; x < half.width; ++x) {
                const glm::vec3 sum = map.at(2 * x, 2 * y) + map.at(2 * x + 1, 2 * y) + map.at(2 * x, 2 * y + 1) +
                                      map.at(2 * x + 1, 2 * y + 1);
                float* out = half.rgb.data() + (std::size_t(y) * half.width + x) * 3;
                out[0] = sum.r * 0.25f;
                out[1] = sum.g * 0.25f;
                out[2] = sum.b * 0.25f;
            }
        map = std::move(half);
    }
    return map;
}

std::shared_ptr<const FloatImage> builtin_map(BuiltinEnvironment which) {
    static std::map<BuiltinEnvironment, std::shared_ptr<const FloatImage>> made;
    auto& map = made[which];
    if (!map) map = std::make_shared<const FloatImage>(make_builtin_environment(which));
    return map;
}

}  // namespace

bool is_builtin_environment(const std::string& text) {
    return text.empty() || builtin_environment(text).has_value();
}

SceneEnvironment make_environment(const std::string& name_or_path, Diagnostics& diagnostics) {
    SceneEnvironment environment;
    if (name_or_path.empty()) return environment;
    if (const auto builtin = builtin_environment(name_or_path)) {
        if (*builtin == BuiltinEnvironment::None) return environment;
        environment.name = name_or_path;
        environment.map = builtin_map(*builtin);
        return environment;
    }
    std::optional<FloatImage> map = load_hdr_image(name_or_path, diagnostics);
    if (!map) {
        diagnostics.warn(name_or_path, 0, "environment not loaded: lit by the built-in studio instead");
        environment.name = "studio";
        environment.map = builtin_map(BuiltinEnvironment::Studio);
        return environment;
    }
    if (map->width > kMaxEnvironmentWidth) {
        const int width = map->width, height = map->height;
        *map = fit_width(std::move(*map));
        diagnostics.info(name_or_path, 0,
                         std::to_string(width) + "x" + std::to_string(height) + " environment reduced to " +
                             std::to_string(map->width) + "x" + std::to_string(map->height) + " (at most " +
                             std::to_string(kMaxEnvironmentWidth) + " wide)");
    }
    environment.name = name_or_path;
    environment.map = std::make_shared<const FloatImage>(std::move(*map));
    return environment;
}

void set_environment(Scene& scene, SceneEnvironment environment) {
    environment.intensity = scene.environment.intensity;
    environment.rotation_degrees = scene.environment.rotation_degrees;
    scene.environment = std::move(environment);
}

}  // namespace lucerna
