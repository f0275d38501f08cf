#pragma once
// The shadow tests' measure: IoU of the pixels a picture shows in shadow against a CPU ray cast, leaving out the
// pixels whose 3x3 neighbourhood the ray cast classifies both ways (the one-pixel border) or not at all (the caster's
// own pixels, light too faint to tell).
#include <optional>

namespace lucerna::test {

// cpu(x, y): the ray cast's verdict (nullopt: not classified); gpu(x, y): whether the picture shows shadow there.
template <class Cpu, class Gpu>
double shadow_iou(int width, int height, Cpu cpu, Gpu gpu, int* shadowed_count = nullptr) {
    int inter = 0, uni = 0, cpu_count = 0;
    for (int y = 1; y < height - 1; ++y)
        for (int x = 1; x < width - 1; ++x) {
            bool any = false, all = true, unknown = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const std::optional<bool> c = cpu(x + dx, y + dy);
                    if (!c) unknown = true;
                    any |= c.value_or(false), all &= c.value_or(false);
                }
            if (unknown || any != all) continue;
            const bool g = gpu(x, y);
            inter += g && all ? 1 : 0;
            uni += g || all ? 1 : 0;
            cpu_count += all ? 1 : 0;
        }
    if (shadowed_count) *shadowed_count = cpu_count;
    return uni > 0 ? double(inter) / double(uni) : 0.0;
}

}  // namespace lucerna::test
