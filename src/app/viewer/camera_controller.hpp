#pragma once
// Turns mouse and keyboard input into a Camera. Orbit mode circles the target (drag), pans (right/middle drag or
// shift+drag) and zooms (wheel); fly mode moves the eye (WASD, Q/E down/up, shift faster) and turns it (drag).
// The camera it was given is used unchanged until the first input, so an untouched viewer draws exactly the camera
// that `lucerna render` would choose.
#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace lucerna::viewer {

struct FlyKeys {
    float forward = 0, right = 0, up = 0;  // -1..1 each
    bool fast = false;
};

class CameraController {
public:
    // The camera "reset" returns to, and the scene bounds that size movement speeds and clip planes.
    void set_home(const Camera& home, const Bounds& bounds);
    void reset() { camera_ = home_; }
    // Keeps the viewing direction and moves back until the bounds fit the view.
    void frame_scene();

    void orbit(glm::vec2 pixels);
    void pan(glm::vec2 pixels, int viewport_height);
    void zoom(float wheel_steps);
    void look(glm::vec2 pixels);
    void fly(const FlyKeys& keys, float seconds);

    bool fly_mode = false;
    const Camera& camera() const { return camera_; }
    Camera& camera() { return camera_; }
    float distance() const { return glm::length(camera_.eye - camera_.target); }

    // Near and far planes around the scene for the current eye (after any move, including typed-in positions).
    void update_clip_planes();

private:
    glm::vec3 forward() const;
    glm::vec3 right() const;

    Camera home_;
    Camera camera_;
    Bounds bounds_{glm::vec3(-1.0f), glm::vec3(1.0f)};
};

}  // namespace lucerna::viewer
