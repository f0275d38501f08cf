// Cameras without a GL context: a valid view for any direction (straight down or up included), and auto-framing
// that keeps the whole scene inside both the vertical and the horizontal field of view at any aspect.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/scene.hpp"

namespace lucerna::test {
namespace {

bool all_finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// The target projects to the middle of the picture and a point off the axis somewhere on it: a usable view.
void expect_usable_view(const Camera& camera) {
    const glm::mat4 view = camera.view();
    ASSERT_TRUE(all_finite(view)) << "eye " << camera.eye.x << "," << camera.eye.y << "," << camera.eye.z;
    const glm::vec4 target = camera.projection(1.0f) * view * glm::vec4(camera.target, 1.0f);
    ASSERT_GT(target.w, 0.0f);
    EXPECT_NEAR(target.x / target.w, 0.0f, 1e-4f);
    EXPECT_NEAR(target.y / target.w, 0.0f, 1e-4f);
}

TEST(Camera, LookingStraightDownOrUpHasAValidView) {
    Camera down;  // `render --camera 0,12,0:0,0,0`: the default up (0, 1, 0) is parallel to the view direction
    down.eye = {0, 12, 0};
    down.target = {0, 0, 0};
    expect_usable_view(down);
    // Looking down, the top of the picture points to -Z (as if pitched down from looking along -Z).
    const glm::vec4 ahead = down.view() * glm::vec4(0, 0, -1, 1);
    EXPECT_GT(ahead.y, 0.5f);

    Camera up = down;
    up.eye = {1, -5, 2};
    up.target = {1, 3, 2};
    expect_usable_view(up);

    Camera sideways;  // an up vector given along the view direction
    sideways.eye = {0, 0, 5};
    sideways.target = {0, 0, 0};
    sideways.up = {0, 0, -2};
    expect_usable_view(sideways);

    Camera zero_up;
    zero_up.up = glm::vec3(0.0f);
    expect_usable_view(zero_up);

    Camera ordinary;  // an up vector that works is kept as it is
    ordinary.eye = {3, 2, 5};
    ordinary.up = {0.1f, 1, 0};
    EXPECT_EQ(ordinary.view_up(), ordinary.up);
}

// The box's eight corners in normalised device coordinates of `camera` at `aspect`: the largest |x| and |y|.
glm::vec2 extent_on_screen(const Camera& camera, const Bounds& b, float aspect) {
    const glm::mat4 m = camera.projection(aspect) * camera.view();
    glm::vec2 extent(0.0f);
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 p =
            m * glm::vec4((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z, 1.0f);
        extent = glm::max(extent, glm::abs(glm::vec2(p) / p.w));
    }
    return extent;
}

TEST(Camera, AutoFramingFitsBothFieldsOfViewAtAnyAspect) {
    const Bounds tile{{-1, -1, -0.05f}, {1, 1, 0.05f}};          // a square tile facing the camera (the mirror test)
    const Bounds figure{{-0.8f, 0, -0.3f}, {0.8f, 3.9f, 0.3f}};  // a standing figure (the Nanosuit)
    const Bounds wide{{-10, 0, -1}, {10, 1, 1}};                 // a long low wall
    for (const Bounds& b : {tile, figure, wide})
        for (float aspect : {200.0f / 640.0f, 360.0f / 640.0f, 90.0f / 160.0f, 1.0f, 16.0f / 9.0f, 4.0f}) {
            const Camera camera = frame_bounds(b, 45.0f, aspect);
            const glm::vec2 extent = extent_on_screen(camera, b, aspect);
            EXPECT_LE(extent.x, 1.0f) << "aspect " << aspect << ": cut off at the sides";
            EXPECT_LE(extent.y, 1.0f) << "aspect " << aspect << ": cut off at the top or bottom";
            // (The bounding sphere fills the height: a long low wall at 4:1 fills only a quarter of it.)
            EXPECT_GT(std::max(extent.x, extent.y), 0.2f) << "aspect " << aspect << ": too small";
            if (aspect >= 1.0f) {
                // Landscape pictures keep today's framing (the vertical field binds): golden images are unchanged.
                const Camera vertical = frame_bounds(b);
                EXPECT_EQ(camera.eye, vertical.eye);
                EXPECT_EQ(camera.near_plane, vertical.near_plane);
                EXPECT_EQ(camera.far_plane, vertical.far_plane);
            }
        }
    // A portrait picture of the tile moves back (the horizontal field binds).
    EXPECT_GT(glm::length(frame_bounds(tile, 45.0f, 0.5625f).eye - tile.center()),
              glm::length(frame_bounds(tile).eye - tile.center()) * 1.2f);
    // parse_camera's "auto" frames for the aspect too.
    EXPECT_EQ(parse_camera("auto", tile, 0.5625f).eye, frame_bounds(tile, 45.0f, 0.5625f).eye);
}

}  // namespace
}  // namespace lucerna::test
