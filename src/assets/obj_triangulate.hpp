#pragma once
// Polygon triangulation for OBJ faces: always n - 2 triangles with the polygon's winding.
//   - convex polygons: a fan (quads split along the shorter diagonal, as tinyobjloader does);
//   - concave polygons: ear clipping in the polygon's best-fit plane (a concave quad along its reflex corner);
//   - concave polygons above kMaxEarClipCorners: a fan (ear clipping is quadratic or worse in the corner count).
// Self-intersecting or degenerate polygons that ear clipping cannot finish get a fan for what is left.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace lucerna::obj {

constexpr std::size_t kMaxEarClipCorners = 256;

enum class Triangulation { Triangle, Fan, EarClipped, LargeFan, FanFallback };

// Appends 3 * (n - 2) corner indices (0 .. n-1) to `out`. `scratch` is reused between calls.
Triangulation triangulate(const glm::vec3* points, std::size_t n, std::vector<std::uint32_t>& out,
                          std::vector<std::uint32_t>& scratch);

}  // namespace lucerna::obj
