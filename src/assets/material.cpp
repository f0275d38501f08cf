#include "assets/material.hpp"

#include <cmath>

namespace lucerna {

glm::mat3 TextureMap::uv_matrix() const {
    // glm matrices are column-major: mat3(column0, column1, column2).
    const glm::mat3 scale_offset(glm::vec3(scale.x, 0, 0), glm::vec3(0, scale.y, 0), glm::vec3(offset, 1));
    if (!gltf_uv) return scale_offset;  // OBJ: uv * scale + offset
    // KHR_texture_transform in glTF's v-down UV space: T(offset) * R(rotation) * S(scale), where R turns the UVs
    // "counter-clockwise" as the extension's sample model and the three.js/Babylon implementations do:
    // u' = c u + s v, v' = -s u + c v (KhronosGroup/glTF issue 1563 on the README's listing).
    const float c = std::cos(rotation), s = std::sin(rotation);
    const glm::mat3 rotate(glm::vec3(c, -s, 0), glm::vec3(s, c, 0), glm::vec3(0, 0, 1));
    const glm::mat3 translate(glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(offset, 1));
    const glm::mat3 scaling(glm::vec3(scale.x, 0, 0), glm::vec3(0, scale.y, 0), glm::vec3(0, 0, 1));
    // Our vertex UVs are (u, 1 - v) and our images bottom-up, so conjugate by the flip F(u, v) = (u, 1 - v).
    const glm::mat3 flip(glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 1, 1));
    return flip * translate * rotate * scaling * flip;
}

}  // namespace lucerna
