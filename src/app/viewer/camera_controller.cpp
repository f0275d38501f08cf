#include "app/viewer/camera_controller.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

namespace lucerna::viewer {

namespace {
constexpr float kRadiansPerPixel = 0.006f;
constexpr float kZoomPerStep = 0.88f;
constexpr float kMinPolar = 0.02f;  // keep the view direction off the up axis, where orbiting would flip

glm::vec3 rotate(const glm::vec3& v, float angle, const glm::vec3& axis) {
    return glm::vec3(glm::rotate(glm::mat4(1.0f), angle, axis) * glm::vec4(v, 0.0f));
}

// Rotates `offset` (eye - target, or the view direction) by yaw about `up` and pitch about the side axis, refusing
// pitches that would carry it over the pole.
glm::vec3 turn(const glm::vec3& offset, const glm::vec3& up, float yaw, float pitch) {
    glm::vec3 v = rotate(offset, yaw, up);
    const glm::vec3 side = glm::cross(up, v);
    if (glm::length(side) < 1e-6f) return v;  // already on the pole (a scene camera looking straight down)
    const glm::vec3 pitched = rotate(v, pitch, glm::normalize(side));
    const float polar = std::acos(std::clamp(glm::dot(glm::normalize(pitched), glm::normalize(up)), -1.0f, 1.0f));
    return (polar > kMinPolar && polar < std::numbers::pi_v<float> - kMinPolar) ? pitched : v;
}
}  // namespace

glm::vec3 CameraController::forward() const {
    const glm::vec3 d = camera_.target - camera_.eye;
    // Typed-in numbers can put the eye on the target; keep a direction rather than spreading NaNs.
    return glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(0.0f, 0.0f, -1.0f);
}

glm::vec3 CameraController::right() const {
    const glm::vec3 r = glm::cross(forward(), camera_.up);
    return glm::length(r) > 1e-6f ? glm::normalize(r) : glm::vec3(1.0f, 0.0f, 0.0f);  // looking straight up or down
}

void CameraController::set_home(const Camera& home, const Bounds& bounds) {
    home_ = home;
    camera_ = home;
    bounds_ = bounds;
}

void CameraController::frame_scene() {
    const glm::vec3 direction = -forward();
    const float radius = std::max(bounds_.radius(), 1e-3f);
    const float distance = radius / std::sin(glm::radians(camera_.fov_y_degrees) * 0.5f);
    camera_.target = bounds_.center();
    camera_.eye = camera_.target + direction * distance;
    if (camera_.orthographic) camera_.ortho_half_height = radius;  // the bounding sphere fills the height
    update_clip_planes();
}

void CameraController::orbit(glm::vec2 pixels) {
    const glm::vec3 offset = camera_.eye - camera_.target;
    camera_.eye = camera_.target + turn(offset, camera_.up, -pixels.x * kRadiansPerPixel, -pixels.y * kRadiansPerPixel);
    update_clip_planes();
}

void CameraController::pan(glm::vec2 pixels, int viewport_height) {
    // World units per pixel at the target's depth, so the point under the cursor follows it.
    const float half_height = camera_.orthographic ? camera_.ortho_half_height
                                                   : distance() * std::tan(glm::radians(camera_.fov_y_degrees) * 0.5f);
    const float per_pixel = 2.0f * half_height / float(std::max(viewport_height, 1));
    const glm::vec3 r = right();
    const glm::vec3 u = glm::cross(r, forward());
    const glm::vec3 move = (-pixels.x * r + pixels.y * u) * per_pixel;
    camera_.eye += move;
    camera_.target += move;
    update_clip_planes();
}

void CameraController::zoom(float wheel_steps) {
    if (camera_.orthographic) {  // moving closer changes nothing: zoom scales the view instead
        camera_.ortho_half_height =
            std::max(camera_.ortho_half_height * std::pow(kZoomPerStep, wheel_steps), bounds_.radius() * 1e-4f + 1e-6f);
        return;
    }
    const float d = std::max(distance() * std::pow(kZoomPerStep, wheel_steps), bounds_.radius() * 1e-3f);
    camera_.eye = camera_.target - forward() * d;
    update_clip_planes();
}

void CameraController::look(glm::vec2 pixels) {
    const float d = distance();
    const glm::vec3 dir = turn(forward(), camera_.up, -pixels.x * kRadiansPerPixel, -pixels.y * kRadiansPerPixel);
    camera_.target = camera_.eye + glm::normalize(dir) * d;
    update_clip_planes();
}

void CameraController::fly(const FlyKeys& keys, float seconds) {
    if (keys.forward == 0 && keys.right == 0 && keys.up == 0) return;
    // Crossing the scene takes about four seconds (one with shift).
    const float speed = std::max(bounds_.radius(), 1e-3f) * (keys.fast ? 2.0f : 0.5f);
    const glm::vec3 move =
        (keys.forward * forward() + keys.right * right() + keys.up * glm::normalize(camera_.up)) * speed * seconds;
    camera_.eye += move;
    camera_.target += move;
    update_clip_planes();
}

void CameraController::update_clip_planes() {
    // As frame_bounds does: planes that just enclose the scene, with a near plane that never reaches zero.
    const float radius = std::max(bounds_.radius(), 1e-3f);
    const float to_center = glm::length(camera_.eye - bounds_.center());
    camera_.near_plane = std::max(to_center - radius * 1.5f, std::max(to_center, radius) * 1e-3f);
    camera_.far_plane = to_center + radius * 2.0f;
}

}  // namespace lucerna::viewer
