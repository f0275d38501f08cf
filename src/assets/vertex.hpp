#pragma once
// The vertex every geometry uses (one layout shared with the vertex shader and shaders/deform.comp) and a box.
#include <glm/glm.hpp>

namespace lucerna {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz tangent, w handedness (+1/-1): B = w * cross(N, T)
};
static_assert(sizeof(Vertex) == 48, "Vertex layout is shared with the vertex shader");

// What a few glTF meshes add per vertex: COLOR_0 (multiplies the base colour) and TEXCOORD_1 (for maps that name
// texCoord 1). A second vertex stream, only for meshes that have them (MeshData::extras), so every other mesh keeps
// the 48-byte Vertex.
struct VertexExtra {
    glm::vec4 color{1.0f};
    glm::vec2 uv1{0.0f};  // v up, as Vertex::uv
};
static_assert(sizeof(VertexExtra) == 24, "VertexExtra layout is shared with the vertex shader");

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return max - min; }
    float radius() const { return glm::length(size()) * 0.5f; }
};

}  // namespace lucerna
