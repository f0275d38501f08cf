#pragma once
// Cascaded shadow maps on the CPU (docs/shadows.md): where the cascades split the view, and each cascade's light
// projection. Pure math, no GL: unit-tested, and the one place these choices are made.
//   - Splits: the practical scheme (Zhang et al. 2006), lambda x logarithmic + (1 - lambda) x uniform between the
//     near plane and the shadow distance.
//   - Fit: each cascade covers the bounding sphere of its slice of the view frustum. The sphere depends only on the
//     slice's distances, the field of view and the aspect, not on where the camera looks, so turning the camera
//     leaves the cascade's size unchanged.
//   - Stable: the sphere's centre, seen from the light, is snapped to whole texels, so moving the camera moves the
//     shadow map by whole texels and shadow edges do not shimmer; the depth range ends on whole texels too, so a
//     camera moved by less than a texel keeps the projection exactly (render/shadow_cache.hpp keeps its layer).
//   - Depth: from the light's side of the scene's bounding sphere (every caster that can shadow the slice) to the
//     far side of the cascade's sphere.
#include <array>
#include <glm/glm.hpp>

#include "assets/vertex.hpp"
#include "common/bindings.h"
#include "scene/components.hpp"

namespace lucerna {

struct ShadowCascade {
    glm::mat4 view_proj{1.0f};                  // world -> clip, orthographic
    float split_near = 0.0f, split_far = 0.0f;  // the view distances it covers
    float radius = 0.0f;                        // of the slice's bounding sphere (the projection is 2 radius wide)
    float texel = 0.0f;                         // world size of one texel: 2 radius / resolution
};

struct CascadeSetup {
    int count = 4;
    int resolution = 1024;
    float lambda = 0.75f;
    float max_distance = 0.0f;  // 0: where the scene's bounds end (at most the far plane)
};

// The split distances: splits[i] is where cascade i ends (i < count), splits[count - 1] = far.
std::array<float, MAX_SHADOW_CASCADES> cascade_splits(float near_plane, float far_plane, int count, float lambda);

// The distance shadows reach: just past the farthest point of the scene's bounds along the view, within the far
// plane (and max_distance when given).
float shadow_distance(const Camera& camera, const Bounds& scene, float max_distance);

// Where the splits start: the nearest point of the scene's bounds along the view (the near plane from inside it), at
// most half the shadow distance.
float shadow_start(const Camera& camera, const Bounds& scene, float shadow_far);

// Whether a caster inside the sphere (world centre, radius) can shadow anything `cascade` covers: it overlaps the
// cascade's projection across the light and is not wholly behind the cascade's far side (casters before its near
// side do not occur: it starts at the light's side of the scene's bounds). Conservative, from the sphere's extent
// along each axis of the orthographic projection: a caster it leaves out would draw no texel of the cascade.
bool caster_in_cascade(const ShadowCascade& cascade, glm::vec3 centre, float radius);

// The cascades for `camera` (its picture's aspect) and a directional light shining from `to_light` (unit).
std::array<ShadowCascade, MAX_SHADOW_CASCADES> fit_cascades(const Camera& camera, float aspect, glm::vec3 to_light,
                                                            const Bounds& scene, const CascadeSetup& setup);

}  // namespace lucerna
