#include "app/viewer/light_rig.hpp"

#include <cmath>

namespace lucerna::viewer {

void LightRig::capture(const Scene& scene) {
    own_ = scene.lights;
    built_extra_ = -1;
    dirty_ = true;
}

void LightRig::rebuild_sources(Scene& scene, const LightSettings& settings) {
    // add_random_point_lights only reads the scene's bounds, so these match `--lights N --seed S` exactly.
    scene.lights = own_;
    add_random_point_lights(scene, settings.extra, settings.seed);
    sources_ = scene.lights;
    built_extra_ = settings.extra;
    built_seed_ = settings.seed;
}

void LightRig::apply(Scene& scene, const LightSettings& settings, double seconds) {
    if (settings.extra != built_extra_ || settings.seed != built_seed_) {
        rebuild_sources(scene, settings);
        dirty_ = true;
    }
    const bool changed = settings.radius_scale != applied_.radius_scale ||
                         settings.intensity_scale != applied_.intensity_scale || settings.animate != applied_.animate;
    if (!dirty_ && !changed && !settings.animate) return;

    scene.lights = sources_;  // reuses the vector's storage
    const float reach = scene.bounds().radius() * 0.08f;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        Light& light = scene.lights[i];
        light.intensity *= settings.intensity_scale;
        if (!light.local()) continue;
        light.radius *= settings.radius_scale;
        if (settings.animate) {
            // Each light circles its own place with its own phase and direction, so the picture keeps changing.
            const double phase = double(i) * 2.399963;  // golden angle
            const double angle = seconds * settings.speed * (i % 2 ? 1.0 : -1.0) + phase;
            light.position += glm::vec3(std::cos(angle), 0.35 * std::sin(angle * 1.7), std::sin(angle)) * reach;
        }
    }
    applied_ = settings;
    dirty_ = false;
}

}  // namespace lucerna::viewer
