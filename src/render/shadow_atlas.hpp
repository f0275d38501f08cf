#pragma once
// Shadows of point and spot lights on the CPU (docs/shadows.md): which lights get them this frame, how large their
// maps are, where the maps go in the atlas and each face's projection. Pure math, no GL: unit-tested.
//   - Importance: the light's brightness (luminance of colour x intensity; an inverse-square light's a quarter of its
//     range away) x the share of the screen its bounding sphere covers, 0 when the sphere is outside the view. The K
//     most important lights with importance > 0 are shadowed; ties go to the lower index. It depends on the scene
//     and the camera only, so every mode shadows the same lights.
//   - Faces: a spot whose cone opens up to 60 degrees from its axis has one (a perspective map along the axis); a
//     point light, or a wider spot, six (a cube, +X -X +Y -Y +Z -Z).
//   - Size: the most important light's faces are `resolution` texels wide, the others scaled by the square root of
//     their importance against it (a share of the screen is an area; the texel count per side follows its side),
//     down to a power of two, at least kMinShadowTile; and at most the power of two at or above the diameter in
//     pixels of the light's disc on the screen (no more texels than the pixels they shade: a light far away, or a
//     small picture, gets small faces). When all faces do not fit `max_layers` layers, every face is halved (to at
//     least kMinShadowTile) until they do.
//   - Packing: power-of-two squares, largest first, along a Z-order curve: each lands on a multiple of its own size,
//     so the squares tile the layers without gaps (exact, no search).
//   - Border: each face's projection is widened so that its outer kShadowFaceBorder texels lie past the face: filter
//     taps near a cube's edge read depth in the right direction instead of the next tile.
#include <array>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "scene/components.hpp"

namespace lucerna {

inline constexpr int kMinShadowTile = 32;
inline constexpr int kShadowFaceBorder = 3;  // texels: the 5-wide filter reaches 2.5 texels from the point

// A point or spot light that may cast shadows, as the shaders see it.
struct LocalShadowLight {
    glm::vec3 position{0.0f};
    float radius = 1.0f;
    glm::vec4 spot{0.0f, 0.0f, 0.0f, 1.0f};  // the packed cone (common/light_shape.h)
    float brightness = 1.0f;                 // luminance of colour x intensity (see local_shadow_brightness)
};

struct LocalShadowSetup {
    int lights = 8;         // K: at most this many shadowed lights (0: none), up to MAX_SHADOW_LIGHTS
    int resolution = 512;   // texels per side of the most important light's faces
    int layer_size = 1024;  // texels per side of a layer of the shadow texture
    int max_layers = 4;     // layers the atlas may take
    int screen_pixels = 0;  // the picture's width x height (0: faces not limited by the light's size on screen)
};

struct ShadowFace {
    glm::mat4 view_proj{1.0f};  // world -> clip (perspective from the light, the tile's border included)
    int layer = 0;              // in the atlas (0: its first layer)
    glm::ivec2 origin{0};       // texels
    int size = 0;               // texels per side
    int light = 0;              // index into LocalShadowPlan::lights
};

struct ShadowedLight {
    int light = 0;  // index into the lights given to plan_local_shadows
    float importance = 0.0f;
    float share = 0.0f;  // of the screen (light_screen_share)
    int first_face = 0, faces = 0;
    int size = 0;              // texels per side of each face
    float texel_scale = 0.0f;  // world size of a texel one unit from the light (x the distance elsewhere)
    float near_plane = 0.0f;
};

struct LocalShadowPlan {
    std::vector<ShadowedLight> lights;  // most important first
    std::vector<ShadowFace> faces;      // each light's faces in a row (ShadowedLight::first_face)
    int layers = 0;                     // atlas layers the faces take
};

// Brightness for importance: luminance of colour x intensity; an inverse-square light's divided by (radius / 4)^2.
float local_shadow_brightness(glm::vec3 color_intensity, bool inverse_square, float radius);

// The share of the screen (0..1) the light's bounding sphere covers for `camera` (its picture's aspect), 0 when the
// sphere is outside the view.
float light_screen_share(const LocalShadowLight& light, const Camera& camera, float aspect);

// The light's importance: brightness x its screen share.
float light_importance(const LocalShadowLight& light, const Camera& camera, float aspect);

LocalShadowPlan plan_local_shadows(std::span<const LocalShadowLight> lights, const Camera& camera, float aspect,
                                   const LocalShadowSetup& setup);

// The six planes (ax + by + cz + d >= 0 inside, normalised) of the frustum of a GL clip-space matrix.
std::array<glm::vec4, 6> frustum_planes(const glm::mat4& view_proj);

// Whether a sphere may be inside the frustum (conservative: false only when it is wholly outside one plane).
bool sphere_in_frustum(const std::array<glm::vec4, 6>& planes, glm::vec3 centre, float radius);

// Whether the face may be sampled from what `camera_planes` sees: false only when its frustum lies wholly outside one
// of the planes by more than `margin` (the receivers' normal offset can push a visible point a little past the view).
bool face_visible(const ShadowFace& face, const std::array<glm::vec4, 6>& camera_planes, float margin);

}  // namespace lucerna
