#include "assets/obj_triangulate.hpp"

#include <cmath>

namespace lucerna::obj {

namespace {

struct Plane {
    int u = 0, v = 1;          // the two axes kept when projecting
    float orientation = 1.0f;  // sign of the projected polygon's area (+1 when it is zero)
};

// Newell's normal picks the projection that keeps the polygon largest.
Plane best_plane(const glm::vec3* p, std::size_t n) {
    glm::vec3 normal(0.0f);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3& a = p[i];
        const glm::vec3& b = p[(i + 1) % n];
        normal += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const glm::vec3 m = glm::abs(normal);
    Plane plane;
    float along = normal.z;
    if (m.x >= m.y && m.x >= m.z) {
        plane = {1, 2, 1.0f};
        along = normal.x;
    } else if (m.y >= m.z) {
        plane = {2, 0, 1.0f};
        along = normal.y;
    }
    plane.orientation = along < 0.0f ? -1.0f : 1.0f;
    return plane;
}

struct P2 {
    float x, y;
};

P2 project(const glm::vec3& p, const Plane& plane) {
    return {p[plane.u], p[plane.v]};
}

float cross(P2 a, P2 b, P2 c) {
    return (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
}

// Convex: every turn goes the polygon's way (or straight), and the edges wind around once.
bool convex(const glm::vec3* p, std::size_t n, const Plane& plane) {
    int flips_x = 0, flips_y = 0;
    int last_sx = 0, last_sy = 0, first_sx = 0, first_sy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const P2 a = project(p[i], plane), b = project(p[(i + 1) % n], plane), c = project(p[(i + 2) % n], plane);
        if (cross(a, b, c) * plane.orientation < 0.0f) return false;
        const float dx = b.x - a.x, dy = b.y - a.y;
        const int sx = dx > 0.0f ? 1 : dx < 0.0f ? -1 : 0;
        const int sy = dy > 0.0f ? 1 : dy < 0.0f ? -1 : 0;
        if (sx) {
            if (last_sx && sx != last_sx) ++flips_x;
            if (!first_sx) first_sx = sx;
            last_sx = sx;
        }
        if (sy) {
            if (last_sy && sy != last_sy) ++flips_y;
            if (!first_sy) first_sy = sy;
            last_sy = sy;
        }
    }
    if (first_sx && last_sx != first_sx) ++flips_x;
    if (first_sy && last_sy != first_sy) ++flips_y;
    return flips_x <= 2 && flips_y <= 2;
}

void push(std::vector<std::uint32_t>& out, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    out.push_back(a);
    out.push_back(b);
    out.push_back(c);
}

void fan(std::size_t n, std::vector<std::uint32_t>& out) {
    for (std::uint32_t i = 1; i + 1 < n; ++i) push(out, 0, i, i + 1);
}

// Whether q lies inside or on triangle abc (of the given orientation).
bool inside(P2 a, P2 b, P2 c, P2 q, float orientation) {
    return cross(a, b, q) * orientation >= 0.0f && cross(b, c, q) * orientation >= 0.0f &&
           cross(c, a, q) * orientation >= 0.0f;
}

bool ear_clip(const glm::vec3* p, std::size_t n, const Plane& plane, std::vector<std::uint32_t>& out,
              std::vector<std::uint32_t>& ring) {
    ring.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) ring[i] = i;
    std::size_t start = 0;
    while (ring.size() > 3) {
        const std::size_t m = ring.size();
        bool clipped = false;
        for (std::size_t step = 0; step < m && !clipped; ++step) {
            const std::size_t i = (start + step) % m;
            const std::uint32_t ia = ring[(i + m - 1) % m], ib = ring[i], ic = ring[(i + 1) % m];
            const P2 a = project(p[ia], plane), b = project(p[ib], plane), c = project(p[ic], plane);
            if (cross(a, b, c) * plane.orientation <= 0.0f) continue;  // reflex or straight: not an ear
            bool empty = true;
            for (std::size_t j = 0; j < m && empty; ++j) {
                const std::uint32_t k = ring[j];
                if (k == ia || k == ib || k == ic) continue;
                const P2 q = project(p[k], plane);
                if ((q.x == a.x && q.y == a.y) || (q.x == b.x && q.y == b.y) || (q.x == c.x && q.y == c.y)) continue;
                empty = !inside(a, b, c, q, plane.orientation);
            }
            if (!empty) continue;
            push(out, ia, ib, ic);
            ring.erase(ring.begin() + std::ptrdiff_t(i));
            start = i % ring.size();
            clipped = true;
        }
        if (!clipped) {
            // Degenerate or self-intersecting: a fan over what is left keeps the triangle count.
            for (std::size_t k = 1; k + 1 < ring.size(); ++k) push(out, ring[0], ring[k], ring[k + 1]);
            return false;
        }
    }
    push(out, ring[0], ring[1], ring[2]);
    return true;
}

// Quads are most faces of most files: their own path, no modulo and no ring.
Triangulation quad(const glm::vec3* p, std::vector<std::uint32_t>& out) {
    const glm::vec3 d02 = p[2] - p[0], d13 = p[3] - p[1];
    const glm::vec3 normal = glm::cross(d02, d13);  // Newell's normal of a quad (twice its area)
    const glm::vec3 m = glm::abs(normal);
    const Plane plane = m.x >= m.y && m.x >= m.z ? Plane{1, 2, normal.x < 0.0f ? -1.0f : 1.0f}
                        : m.y >= m.z             ? Plane{2, 0, normal.y < 0.0f ? -1.0f : 1.0f}
                                                 : Plane{0, 1, normal.z < 0.0f ? -1.0f : 1.0f};
    const P2 q[4] = {project(p[0], plane), project(p[1], plane), project(p[2], plane), project(p[3], plane)};
    static constexpr std::uint32_t kPrev[4] = {3, 0, 1, 2}, kNext[4] = {1, 2, 3, 0}, kOpposite[4] = {2, 3, 0, 1};
    for (std::uint32_t r = 0; r < 4; ++r) {
        if (cross(q[kPrev[r]], q[r], q[kNext[r]]) * plane.orientation >= 0.0f) continue;
        // Concave at r: the diagonal from the reflex corner lies inside.
        push(out, r, kNext[r], kOpposite[r]);
        push(out, r, kOpposite[r], kPrev[r]);
        return Triangulation::EarClipped;
    }
    if (glm::dot(d02, d02) < glm::dot(d13, d13)) {  // the shorter diagonal, as tinyobjloader
        push(out, 0, 1, 2);
        push(out, 0, 2, 3);
    } else {
        push(out, 0, 1, 3);
        push(out, 1, 2, 3);
    }
    return Triangulation::Fan;
}

}  // namespace

Triangulation triangulate(const glm::vec3* p, std::size_t n, std::vector<std::uint32_t>& out,
                          std::vector<std::uint32_t>& scratch) {
    if (n < 3) return Triangulation::Triangle;
    if (n == 3) {
        push(out, 0, 1, 2);
        return Triangulation::Triangle;
    }
    if (n == 4) return quad(p, out);
    const Plane plane = best_plane(p, n);
    if (convex(p, n, plane)) {
        fan(n, out);
        return Triangulation::Fan;
    }
    if (n > kMaxEarClipCorners) {
        fan(n, out);
        return Triangulation::LargeFan;
    }
    return ear_clip(p, n, plane, out, scratch) ? Triangulation::EarClipped : Triangulation::FanFallback;
}

}  // namespace lucerna::obj
