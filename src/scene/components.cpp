#include "scene/components.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace lucerna {

glm::mat4 Transform::matrix() const {
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) * glm::scale(glm::mat4(1.0f), scale);
}

glm::mat4 Camera::view() const {
    return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspective(glm::radians(fov_y_degrees), aspect, near_plane, far_plane);
}

}  // namespace lucerna
