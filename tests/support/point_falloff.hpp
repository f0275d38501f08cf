#pragma once
// The CPU twin of point_attenuation in shaders/common/lighting.glsl: both point-light falloffs, written from the
// formulas in shaders/common/bindings.h.
#include <algorithm>

namespace lucerna::test {

enum class CpuFalloff { Window, InverseSquare };

// Window: (1 - (d/r)^2)^2. InverseSquare (glTF): max(min(1 - (d/r)^4, 1), 0) / d^2.
inline double cpu_point_falloff(double d, double radius, CpuFalloff falloff) {
    const double x = d / radius;
    if (falloff == CpuFalloff::InverseSquare) return std::clamp(1.0 - x * x * x * x, 0.0, 1.0) / (d * d);
    const double w = std::clamp(1.0 - x * x, 0.0, 1.0);
    return w * w;
}

}  // namespace lucerna::test
