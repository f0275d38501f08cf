// The Khronos NormalTangentTest and NormalTangentMirrorTest models (shared assets, CC BY 4.0; SKIPPED without them)
// render as their authors intend: every tile's normal map is a bump, so in the normal view the rendered normal of
// each tile tilts away from the tile's centre (right of centre: +X, above: +Y), mirrored UVs included. Checked for
// supplied tangents (Mirror), MikkTSpace tangents (NormalTangentTest has none) and the derivative frame.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <vector>

#include "scene/scene_loader.hpp"
#include "support/gl_fixture.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

constexpr int kSize = 320;

struct Tile {
    glm::dvec2 sum{0.0};
    std::vector<std::pair<glm::dvec2, glm::dvec2>> pixels;  // screen position, rendered normal xy
};

// Connected regions of pixels whose normal is not the background's; tiles are separated by background.
std::vector<Tile> find_tiles(const Image& image) {
    std::vector<int> label(std::size_t(kSize) * kSize, -1);
    std::vector<Tile> tiles;
    auto drawn = [&](int x, int y) {
        const std::uint8_t* p = image.at(x, y);
        return p[0] + p[1] + p[2] > 0;
    };
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (!drawn(x, y) || label[std::size_t(y) * kSize + x] >= 0) continue;
            Tile tile;
            std::vector<std::pair<int, int>> stack{{x, y}};
            label[std::size_t(y) * kSize + x] = int(tiles.size());
            while (!stack.empty()) {
                auto [cx, cy] = stack.back();
                stack.pop_back();
                const std::uint8_t* p = image.at(cx, cy);
                const glm::dvec2 n(p[0] / 127.5 - 1.0, p[1] / 127.5 - 1.0);
                tile.pixels.push_back({glm::dvec2(cx, cy), n});
                tile.sum += glm::dvec2(cx, cy);
                for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                    const int nx = cx + dx, ny = cy + dy;
                    if (nx < 0 || ny < 0 || nx >= kSize || ny >= kSize || !drawn(nx, ny)) continue;
                    int& l = label[std::size_t(ny) * kSize + nx];
                    if (l >= 0) continue;
                    l = int(tiles.size());
                    stack.push_back({nx, ny});
                }
            }
            tiles.push_back(std::move(tile));
        }
    return tiles;
}

class NormalTangentModels : public GlTest {
protected:
    // Head-on view of the model's front (+Z), normal view: screen x, y are world x, y.
    static Image normal_view(const Scene& scene, TangentMode tangents) {
        const Bounds b = scene.bounds();
        Camera camera;
        camera.target = b.center();
        camera.eye = b.center() + glm::vec3(0, 0, 2.6f * b.radius());
        camera.near_plane = 0.1f * b.radius();
        camera.far_plane = 10.0f * b.radius();
        RenderSettings settings;
        settings.view = ViewMode::Normal;
        settings.toggles.override_tangents = true;
        settings.toggles.tangents = tangents;
        return render(scene, camera, settings, kSize, kSize);
    }
    // Each sizeable tile's rendered normals point away from its centre: mean cosine between the normal's xy and
    // the offset from the centre, over the pixels where the tilt is clear.
    static void expect_bumps(const Image& image, const std::string& what) {
        int checked = 0;
        for (const Tile& tile : find_tiles(image)) {
            if (tile.pixels.size() < 150) continue;  // the "Front" label and slivers
            const glm::dvec2 centre = tile.sum / double(tile.pixels.size());
            double agreement = 0.0;
            int counted = 0;
            for (const auto& [p, n] : tile.pixels) {
                const glm::dvec2 offset = p - centre;
                if (glm::length(n) < 0.15 || glm::length(offset) < 2.0) continue;
                agreement += glm::dot(glm::normalize(n), glm::normalize(offset));
                ++counted;
            }
            if (counted < 50) continue;
            EXPECT_GT(agreement / counted, 0.5) << what << ": tile at (" << centre.x << ", " << centre.y
                                                << ") tilts the wrong way (mean cosine " << agreement / counted << ")";
            ++checked;
        }
        EXPECT_GE(checked, 12) << what << ": expected the model's 15 tiles";
        ::testing::Test::RecordProperty("tiles_" + what, checked);
    }
};

TEST_F(NormalTangentModels, NormalTangentTestMikkTSpaceAndDerivative) {
    LUCERNA_REQUIRE_ASSETS();
    const Scene scene = load_scene(assets_or_empty() / "gltf" / "NormalTangentTest.glb", assets());
    expect_bumps(normal_view(scene, TangentMode::Vertex), "ntt_mikktspace");
    expect_bumps(normal_view(scene, TangentMode::Derivative), "ntt_derivative");
}

TEST_F(NormalTangentModels, NormalTangentMirrorTestSuppliedAndDerivative) {
    LUCERNA_REQUIRE_ASSETS();
    const Scene scene = load_scene(assets_or_empty() / "gltf" / "NormalTangentMirrorTest.glb", assets());
    expect_bumps(normal_view(scene, TangentMode::Vertex), "mirror_supplied");
    expect_bumps(normal_view(scene, TangentMode::Derivative), "mirror_derivative");
}

}  // namespace
}  // namespace lucerna::test
