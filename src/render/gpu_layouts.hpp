#pragma once
// Buffer layouts shared with GLSL. Binding points, units, flags, view ids and limits come from the one header that
// GLSL includes too (shaders/common/bindings.h); the structs mirror common/frame.glsl and common/material.glsl, and
// the static_asserts pin std140/std430 offsets so a change on one side that is not made on the other fails to build.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>

#include "common/bindings.h"

namespace lucerna {

constexpr int kMaxDirectionalLights = MAX_DIRECTIONAL_LIGHTS;

struct FrameUniforms {  // std140, uniform Frame
    glm::mat4 view;
    glm::mat4 proj;
    glm::mat4 view_proj;
    glm::mat4 inv_view_proj;
    glm::vec4 camera_pos;
    glm::vec4 ambient;
    glm::vec4 dir_direction[kMaxDirectionalLights];
    glm::vec4 dir_color[kMaxDirectionalLights];
    glm::uvec4 counts;  // x point lights, y directional lights, z view mode, w ENV_* flags
    glm::vec4 viewport;
    glm::vec4 environment;  // x intensity, y cos(rotation), z sin(rotation), w pre-filtered mip count - 1
};
static_assert(offsetof(FrameUniforms, camera_pos) == 256);
static_assert(offsetof(FrameUniforms, dir_direction) == 288);
static_assert(offsetof(FrameUniforms, counts) == 416);
static_assert(offsetof(FrameUniforms, environment) == 448);
static_assert(sizeof(FrameUniforms) == 464);

struct PointLightGpu {  // std430, buffer PointLights: point and spot lights
    glm::vec4 position_radius;
    glm::vec4 color;  // w: LIGHT_FALLOFF_*
    glm::vec4 spot;   // the cone (shaders/common/light_shape.h); (0, 0, 0, 1) for a point light
};
static_assert(sizeof(PointLightGpu) == 48);

struct ShadowUniforms {                        // std140, uniform Shadows (shaders/common/shadows.glsl)
    glm::mat4 view_proj[MAX_SHADOW_CASCADES];  // world -> each cascade's clip space
    glm::vec4 splits;                          // view distance where each cascade ends
    glm::vec4 texel;                           // world size of a texel of each cascade
    glm::vec4 params;  // x normal offset (texels), y depth bias (texels), z blend band (share), w map size (texels)
    glm::uvec4 info;   // x cascades (0: off), y the shadowed directional light's index, z filter width, w fade out
};
static_assert(offsetof(ShadowUniforms, splits) == 256);
static_assert(sizeof(ShadowUniforms) == 320);

struct LocalShadowUniforms {                     // std140, uniform LocalShadows (shaders/common/shadows.glsl)
    glm::mat4 face_view_proj[MAX_SHADOW_FACES];  // world -> the face's clip space
    glm::vec4 face_rect[MAX_SHADOW_FACES];       // xy the tile's corner (uv), z its size (uv), w its layer
    glm::vec4 light[MAX_SHADOW_LIGHTS];          // x first face, y faces, z texel size one unit away, w near plane
    glm::vec4 params;  // x normal offset (texels), y depth bias (texels), z filter width, w layer size (texels)
    glm::uvec4 count;  // x: the lights with a shadow slot
    // Their indices in the point-light buffer by slot, 4 per row: the shaders' many-light loops leave them out and
    // shade them in a loop of their own (common/lighting.glsl, shade_shadowed_lights).
    glm::uvec4 light_index[MAX_SHADOW_LIGHTS / 4];
};
static_assert(sizeof(LocalShadowUniforms) <= 16384, "GL promises uniform blocks of 16 KiB");

struct MaterialGpu {  // std140 (vec4s only: the same bytes as std430), uniform Materials, one per scene material
    glm::vec4 diffuse_opacity;
    glm::vec4 specular_shininess;      // a: max(Ns, 1)
    glm::vec4 emission_normal_factor;  // a: normal factor
    glm::vec4 uv_scale_offset;
    glm::uvec4 flags;                 // x: MAT_* flags, y: slots reading TEXCOORD_1 (bit UV_SLOT_*)
    glm::vec4 pbr;                    // glTF: metallic, roughness, occlusion strength, alpha cutoff
    glm::vec4 uv_rows[2 * UV_SLOTS];  // glTF: per texture slot, the rows of its 2x3 UV transform
    bool operator==(const MaterialGpu&) const = default;
};
static_assert(offsetof(MaterialGpu, uv_scale_offset) == 48);
static_assert(offsetof(MaterialGpu, pbr) == 80);
static_assert(sizeof(MaterialGpu) == 256);

enum class ViewMode : std::uint32_t {
    Final = VIEW_FINAL,
    Albedo = VIEW_ALBEDO,
    Normal = VIEW_NORMAL,
    Specular = VIEW_SPECULAR,
    Depth = VIEW_DEPTH,
    Position = VIEW_POSITION,
    LightCount = VIEW_LIGHT_COUNT,
    GridLights = VIEW_GRID_LIGHTS,  // tiled/clustered modes
    GridSlices = VIEW_GRID_SLICES,
    BaseColor = VIEW_BASE_COLOR,
    Roughness = VIEW_ROUGHNESS,
    Metallic = VIEW_METALLIC,
    Occlusion = VIEW_OCCLUSION,
    Irradiance = VIEW_IRRADIANCE,
    Reflection = VIEW_REFLECTION,
    Cascades = VIEW_CASCADES,
    MsaaEdges = VIEW_MSAA_EDGES,
};

}  // namespace lucerna
