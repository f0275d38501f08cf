#include "render/pixel_light_lists.hpp"

#include <algorithm>
#include <thread>

namespace lucerna {

PixelLightLists exact_pixel_lists(const SurfaceImage& surface, const std::vector<LightSphere>& lights) {
    PixelLightLists out;
    out.width = surface.width;
    out.height = surface.height;
    out.cells.assign(surface.positions.size(), LightGridCell{});
    out.covered = surface.covered_count();
    if (out.covered == 0 || lights.empty() || surface.height <= 0) return out;
    std::vector<LightSphere> widened = lights;
    for (LightSphere& l : widened) l.radius *= 1.0f + kPixelListRadiusSlack;
    const LightBuckets grid(std::move(widened));

    // Bands of rows per thread, each with its own index list; concatenated in row order afterwards.
    const int threads = int(std::max(1u, std::min(16u, std::thread::hardware_concurrency())));
    const int band = (surface.height + threads - 1) / threads;
    std::vector<std::vector<std::uint32_t>> parts(static_cast<std::size_t>(threads));
    std::vector<int> maxima(static_cast<std::size_t>(threads), 0);
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t)
        workers.emplace_back([&, t] {
            std::vector<int> found;
            std::vector<std::uint32_t>& part = parts[std::size_t(t)];
            for (int y = t * band; y < std::min((t + 1) * band, surface.height); ++y)
                for (int x = 0; x < surface.width; ++x) {
                    const std::size_t i = surface.index(x, y);
                    if (!surface.covered[i]) continue;
                    found.clear();
                    grid.lights_at(surface.positions[i], found);
                    std::sort(found.begin(), found.end());
                    out.cells[i] = {std::uint32_t(part.size()), std::uint32_t(found.size())};
                    part.insert(part.end(), found.begin(), found.end());
                    maxima[std::size_t(t)] = std::max(maxima[std::size_t(t)], int(found.size()));
                }
        });
    for (std::thread& w : workers) w.join();

    std::size_t total = 0;
    for (const auto& part : parts) total += part.size();
    out.indices.reserve(total);
    for (int t = 0; t < threads; ++t) {
        const auto base = std::uint32_t(out.indices.size());
        for (int y = t * band; y < std::min((t + 1) * band, surface.height); ++y)
            for (int x = 0; x < surface.width; ++x) {
                LightGridCell& cell = out.cells[surface.index(x, y)];
                if (cell.count > 0) cell.offset += base;
            }
        out.indices.insert(out.indices.end(), parts[std::size_t(t)].begin(), parts[std::size_t(t)].end());
        out.max_count = std::max(out.max_count, maxima[std::size_t(t)]);
    }
    return out;
}

}  // namespace lucerna
