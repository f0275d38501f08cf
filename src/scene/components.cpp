#include "scene/components.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace lucerna {

glm::mat4 Transform::matrix() const {
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) * glm::scale(glm::mat4(1.0f), scale);
}

// Not glm::decompose: it refuses matrices whose determinant is under float epsilon, i.e. any scale below about
// 0.005 (a millimetre-to-metre node, or gltfpack's dequantisation scale of 0.0009), and the node then landed
// untransformed.
Transform Transform::from_matrix(const glm::mat4& m) {
    Transform t;
    t.translation = glm::vec3(m[3]);
    glm::mat3 axes(m);
    for (int i = 0; i < 3; ++i) t.scale[i] = glm::length(axes[i]);
    if (glm::determinant(axes) < 0.0f) t.scale.x = -t.scale.x;
    for (int i = 0; i < 3; ++i) {
        if (t.scale[i] == 0.0f || !std::isfinite(t.scale[i])) return Transform{};  // degenerate: nothing to draw well
        axes[i] /= t.scale[i];
    }
    t.rotation = glm::normalize(glm::quat_cast(axes));
    return t;
}

glm::vec3 Camera::view_up() const {
    const glm::vec3 forward = target - eye;
    const float forward_length = glm::length(forward), up_length = glm::length(up);
    if (!(forward_length > 0.0f)) return up;  // no direction at all: nothing to pick (scene files refuse it)
    const glm::vec3 f = forward / forward_length;
    if (up_length > 0.0f && glm::length(glm::cross(f, up / up_length)) > 1e-3f) return up;
    // Parallel: glm::lookAt would normalize a zero cross product into NaNs (a black picture).
    if (std::abs(f.y) > 0.5f) return glm::vec3(0.0f, 0.0f, f.y > 0.0f ? 1.0f : -1.0f);
    return glm::vec3(0.0f, 1.0f, 0.0f);
}

glm::mat4 Camera::view() const {
    return glm::lookAt(eye, target, view_up());
}

glm::mat4 Camera::projection(float aspect) const {
    if (orthographic) {
        const float h = ortho_half_height;
        return glm::ortho(-h * aspect, h * aspect, -h, h, near_plane, far_plane);
    }
    return glm::perspective(glm::radians(fov_y_degrees), aspect, near_plane, far_plane);
}

glm::vec3 Camera::forward() const {
    const glm::vec3 f = target - eye;
    const float len = glm::length(f);
    return len > 0.0f ? f / len : glm::vec3(0.0f, 0.0f, -1.0f);
}

}  // namespace lucerna
