#pragma once
// A ray (or segment) against an axis-aligned box, for shadow tests' CPU ray casts.
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <utility>

namespace lucerna::test {

// The ray o + t d for t in (1e-6, t_max) against the box lo..hi (slab test).
inline bool ray_hits_box(glm::dvec3 lo, glm::dvec3 hi, glm::dvec3 o, glm::dvec3 d, double t_max = 1e30) {
    double t0 = 1e-6, t1 = t_max;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-12) {
            if (o[a] < lo[a] || o[a] > hi[a]) return false;
            continue;
        }
        double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta), t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

}  // namespace lucerna::test
