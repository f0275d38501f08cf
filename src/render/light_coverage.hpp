#pragma once
// Which point lights reach which pixels, computed exactly on the CPU: the reference that GPU light culling (tiles,
// clusters) is compared against, and the bench's "lights per pixel". A light reaches a surface point when the
// distance is below its radius, the shaders' cut-off. CPU only: no GL call here, inputs are plain arrays (a depth
// image read back by the caller, or world positions).
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace lucerna {

// A point or spot light as culling sees it (world space): no light at distance >= radius, the shaders' cut-off, nor
// outside a spot's cone. `spot` is the packed cone of PointLightGpu::spot (shaders/common/light_shape.h).
struct LightSphere {
    glm::vec3 position{0.0f};
    float radius = 0.0f;
    glm::vec4 spot{0.0f, 0.0f, 0.0f, 1.0f};  // a point light's
};

// Window-space depth (OpenGL's [0, 1], 1 = nothing drawn), rows bottom-up as read back from GL.
struct DepthImage {
    int width = 0, height = 0;
    std::vector<float> depth;  // width * height (fewer: every pixel uncovered)
    float at(int x, int y) const { return depth[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// shaders/common/gbuffer.glsl reconstruct_position on the CPU: frag_coord is gl_FragCoord.xy (pixel centres at
// +0.5), depth the depth-buffer value in [0, 1] (default glDepthRange, no glClipControl).
glm::vec3 reconstruct_position(glm::vec2 frag_coord, float depth, glm::ivec2 viewport_size,
                               const glm::mat4& inv_view_proj);

// The visible surface of one frame: a world position per pixel, rows bottom-up as GL reads them. A pixel is
// covered when its depth is below 1 (the clear value); uncovered pixels hold no position.
struct SurfaceImage {
    int width = 0, height = 0;
    std::vector<glm::vec3> positions;   // width * height, row-major from the bottom row
    std::vector<std::uint8_t> covered;  // 1 where there is geometry

    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
    std::size_t covered_count() const;
    std::vector<glm::vec3> covered_positions() const;  // in pixel order
};

// From a depth image and the frame's inverse view-projection.
SurfaceImage surface_from_depth(const DepthImage& depth, const glm::mat4& inv_view_proj);

// Lights bucketed in a uniform grid of cells at least as wide as the largest radius, so a query tests only the
// cells around it. Huge radii degenerate it towards brute force, which stays exact.
class LightBuckets {
public:
    explicit LightBuckets(std::vector<LightSphere> lights);

    int count_at(const glm::vec3& p) const;
    // Appends the indices (into the lights given) of every light reaching p, unordered.
    void lights_at(const glm::vec3& p, std::vector<int>& out) const;
    const std::vector<LightSphere>& lights() const { return lights_; }

private:
    template <typename Visit>
    void visit(const glm::vec3& p, Visit&& visit) const;
    glm::ivec3 cell_of(const glm::vec3& p) const;
    int cell_index(const glm::ivec3& c) const { return (c.z * dims_.y + c.y) * dims_.x + c.x; }

    std::vector<LightSphere> lights_;
    float max_radius_ = 0.0f;
    glm::vec3 lo_{0.0f};
    float cell_ = 1.0f;
    glm::ivec3 dims_{1};
    std::vector<int> start_;   // per cell, into sorted_ (one more entry than cells)
    std::vector<int> sorted_;  // light indices by cell
};

struct CoverageStats {
    std::size_t pixels = 0;  // positions counted (covered pixels)
    double average = 0;      // lights per position
    int max = 0;             // most lights on one position
};

// Lights reaching each position, summarised; threaded, exhaustive.
CoverageStats count_lights(const std::vector<glm::vec3>& positions, const std::vector<LightSphere>& lights);

// The exact number of lights reaching each pixel (0 where uncovered), with the same summary over covered pixels.
struct LightsPerPixel {
    int width = 0, height = 0;
    std::vector<int> counts;  // as SurfaceImage::positions
    CoverageStats stats;
};
LightsPerPixel lights_per_pixel(const SurfaceImage& surface, const std::vector<LightSphere>& lights);

// A rectangle of pixels (x, y from the bottom-left, as gl_FragCoord); clipped to the image when queried.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};

// Every light that reaches at least one covered pixel of the rectangle, as ascending indices into grid.lights():
// what a tile's or cluster's light list must contain at least (a conservative culler may add more).
std::vector<int> lights_reaching_rect(const SurfaceImage& surface, const LightBuckets& grid, PixelRect rect);

}  // namespace lucerna
