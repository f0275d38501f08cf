#pragma once
// The scene's lights as the Lights panel shapes them: the scene's own lights plus `extra` seeded point lights
// (add_random_point_lights, as --lights does), radius and intensity scaled, optionally circling their places.
#include <vector>

#include "app/viewer/viewer_state.hpp"
#include "scene/scene.hpp"

namespace lucerna::viewer {

class LightRig {
public:
    // Takes the freshly loaded scene's lights (before any extra ones) as the rig's own.
    void capture(const Scene& scene);
    // Writes scene.lights for this moment. Cheap when nothing changed; with animation on it rewrites positions
    // every frame (no GL work: the renderer uploads the lights each frame anyway).
    void apply(Scene& scene, const LightSettings& settings, double seconds);

private:
    void rebuild_sources(Scene& scene, const LightSettings& settings);
    std::vector<Light> own_;      // the scene's lights as loaded
    std::vector<Light> sources_;  // own_ + the seeded extra lights, unscaled and unmoved
    int built_extra_ = -1;
    unsigned built_seed_ = 0;
    bool dirty_ = true;
    LightSettings applied_;
};

}  // namespace lucerna::viewer
