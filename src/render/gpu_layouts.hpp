#pragma once
// Buffer layouts shared with GLSL (shaders/common/frame.glsl, material.glsl). The static_asserts pin std140/std430
// offsets so a change on one side that is not made on the other fails to compile.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>

namespace lucerna {

constexpr int kMaxDirectionalLights = 4;

struct FrameUniforms {  // std140, binding 0
    glm::mat4 view;
    glm::mat4 proj;
    glm::mat4 view_proj;
    glm::mat4 inv_view_proj;
    glm::vec4 camera_pos;
    glm::vec4 ambient;
    glm::vec4 dir_direction[kMaxDirectionalLights];
    glm::vec4 dir_color[kMaxDirectionalLights];
    glm::uvec4 counts;  // x point lights, y directional lights, z view mode
    glm::vec4 viewport;
};
static_assert(offsetof(FrameUniforms, camera_pos) == 256);
static_assert(offsetof(FrameUniforms, dir_direction) == 288);
static_assert(offsetof(FrameUniforms, counts) == 416);
static_assert(sizeof(FrameUniforms) == 448);

struct PointLightGpu {  // std430, binding 1
    glm::vec4 position_radius;
    glm::vec4 color;
};
static_assert(sizeof(PointLightGpu) == 32);

enum MaterialFlags : std::uint32_t {
    kMatDiffuseMap = 1u,
    kMatNormalMap = 2u,
    kMatSpecularMap = 4u,
    kMatAlphaMap = 8u,
    kMatFlipGreen = 16u,
    kMatVertexTangents = 32u,
};

// Binding points.
constexpr unsigned kFrameUniformBinding = 0;
constexpr unsigned kPointLightBinding = 1;
constexpr unsigned kDiffuseUnit = 0, kNormalUnit = 1, kSpecularUnit = 2, kAlphaUnit = 3;

enum class ViewMode : std::uint32_t { Final = 0, Albedo, Normal, Specular, Depth, Position, LightCount };

}  // namespace lucerna
