// The real light-cull pass (shaders/light_cull.comp through the Renderer) against the CPU oracle
// (tests/support/light_oracle.hpp): in tiled and clustered modes, at a size with partial edge tiles, with lists
// that fit and with a forced overflow (RenderSettings::light_list_limit), the cells, indices and counters the pass
// wrote are the oracle's lists packed with the oracle's overflow policy (check_gpu_lists), up to (cell, light) pairs
// within float noise of the sphere test's boundary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/render_modes.hpp"
#include "scene/hall_setup.hpp"
#include "support/gl_fixture.hpp"
#include "support/light_oracle.hpp"

namespace lucerna::test {
namespace {

struct Culled {
    LightLists gpu;
    CellLightSets cpu;
    // The oracle's lists with every radius (and spot cone) 1e-4 smaller and larger: a (cell, light) pair in `loose` but
    // not in `tight` is within float noise of the test's boundary (the GLSL pow, length and dot of llvmpipe are not
    // libm's, bit for bit), where the GPU may decide either way.
    CellLightSets tight, loose;
    std::uint32_t capacity = 0;
    std::size_t tile_count = 0, light_count = 0;
};

class LightGridGpu : public GlTest {
protected:
    // Renders `scene` in `mode` at w x h (twice: the first frame sizes the lists), reads back what the pass wrote
    // and computes the oracle's lists for the same frame (tiles bounded by the depth buffer read back).
    static Culled cull(const Scene& scene, const char* mode, int w, int h, std::uint32_t limit = 0) {
        RenderSettings settings;
        apply_mode(render_mode(mode), settings);
        settings.light_list_limit = limit;
        settings.shadows.enabled = false;  // the lists are the subject: shadows change none of them, and cost time
        render(scene, scene.camera, settings, w, h);
        render(scene, scene.camera, settings, w, h);
        const bool tiled = settings.culling == LightCulling::Tiled;
        const LightCullPass& pass = renderer().light_cull_pass();
        const glm::mat4 view = scene.camera.view(), proj = scene.camera.projection(float(w) / float(h));
        const LightGrid grid({.width = w,
                              .height = h,
                              .slices = tiled ? 1 : light_grid::kDefaultSlices,
                              .near_plane = scene.camera.near_plane,
                              .far_plane = scene.camera.far_plane},
                             proj);
        const std::vector<LightSphere> lights = culling_lights(scene.lights);
        Culled out;
        out.capacity = pass.index_capacity();
        out.tile_count = grid.tile_count();
        out.light_count = lights.size();
        out.gpu.cells.resize(grid.cell_count());
        out.gpu.indices.resize(out.capacity);
        glGetNamedBufferSubData(pass.cells().id(), 0, GLsizeiptr(out.gpu.cells.size() * sizeof(LightGridCell)),
                                out.gpu.cells.data());
        glGetNamedBufferSubData(pass.indices().id(), 0, GLsizeiptr(out.gpu.indices.size() * 4), out.gpu.indices.data());
        out.gpu.counters = pass.counters();
        const DepthImage depth{w, h, renderer().target().read_depth()};
        const std::vector<TileDepthRange> ranges = tile_depth_ranges(grid, depth, proj);
        // Clustered frames without transparent meshes or MSAA cull only the occupied clusters, depth-bounded.
        const bool tight = renderer().last_plan().facts.tight_clusters;
        const std::vector<TileDepthRange> cluster_ranges =
            tight ? cluster_depth_ranges(grid, depth, proj) : std::vector<TileDepthRange>{};
        const auto lists = [&](float scale) {
            std::vector<LightSphere> scaled = lights;
            for (LightSphere& l : scaled) {
                l.radius *= scale;
                l.spot.w *= 2.0f - scale;  // a spot's cos(outer) the other way: its cone a little narrower or wider
            }
            return tiled   ? cull_tiles(grid, view, scaled, &ranges)
                   : tight ? cull_clusters(grid, view, scaled, &cluster_ranges)
                           : cull_clusters(grid, view, scaled);
        };
        out.cpu = lists(1.0f);
        out.tight = lists(1.0f - 1e-4f);
        out.loose = lists(1.0f + 1e-4f);
        return out;
    }

    static Scene hall_with_lights(int count, unsigned seed) {
        Scene hall = make_hall(assets(), {});
        std::erase_if(hall.lights, [](const Light& l) { return l.type == Light::Type::Point; });
        add_random_point_lights(hall, count, seed);
        return hall;
    }

    static std::size_t total(const CellLightSets& lists) {
        std::size_t n = 0;
        for (const auto& l : lists) n += l.size();
        return n;
    }

    // The GPU's lists are the oracle's, except that a cell may differ in pairs on the boundary (see Culled): such a
    // cell's expected list is the GPU's when tight <= GPU <= loose; they must be rare. The packing (offsets, fallback
    // cells, counters) must then be exactly the oracle's policy.
    // `lists_from`: the run whose GPU lists settle the borderline pairs (an overflowed run's fallback cells hide
    // them; the same frame without the limit shows them).
    static void expect_matches_oracle(const Culled& c, const Culled* lists_from = nullptr) {
        const Culled& l = lists_from ? *lists_from : c;
        CellLightSets expected = c.cpu;
        std::size_t borderline = 0, pairs = 0;
        for (std::size_t cell = 0; cell < expected.size(); ++cell) {
            pairs += c.cpu[cell].size();
            const LightGridCell& g = l.gpu.cells[cell];
            if (g.offset == light_grid::kAllLights || g.count == c.cpu[cell].size()) continue;
            std::vector<std::uint32_t> listed = l.gpu.lights_of(cell, c.light_count);
            std::sort(listed.begin(), listed.end());
            if (std::includes(listed.begin(), listed.end(), c.tight[cell].begin(), c.tight[cell].end()) &&
                std::includes(c.loose[cell].begin(), c.loose[cell].end(), listed.begin(), listed.end())) {
                ++borderline;
                expected[cell] = listed;
            }
        }
        if (borderline)
            std::printf("[ borderline ] %zu cells of %zu pairs differ within float noise\n", borderline, pairs);
        EXPECT_LE(borderline * 10000, pairs + 10000) << "at most one borderline cell per 10000 pairs";
        const std::vector<std::string> problems =
            check_gpu_lists(c.gpu, expected, c.tile_count, c.capacity, c.light_count);
        for (const std::string& p : problems) ADD_FAILURE() << p;
    }
};

TEST_F(LightGridGpu, ListsEqualTheOracleAndOverflowFollowsItsPolicy) {
    const Scene hall = hall_with_lights(1024, 43);
    for (const char* mode : {"clustered-forward", "tiled-forward", "clustered-deferred", "tiled-deferred"})
        for (auto [w, h] : {std::pair{320, 180}, std::pair{333, 201}}) {  // 333x201: partial edge tiles
            SCOPED_TRACE(std::string(mode) + " " + std::to_string(w) + "x" + std::to_string(h));
            const Culled fits = cull(hall, mode, w, h);
            ASSERT_GT(total(fits.cpu), fits.tile_count) << "the lights must fill the lists";
            EXPECT_EQ(fits.gpu.counters.overflowed_cells, 0u);
            expect_matches_oracle(fits);
            const auto limit = std::uint32_t(total(fits.cpu) / 2);
            const Culled overflowed = cull(hall, mode, w, h, limit);
            EXPECT_EQ(overflowed.capacity, limit);
            EXPECT_GT(overflowed.gpu.counters.overflowed_cells, 0u);
            expect_matches_oracle(overflowed, &fits);
        }
}

// An orthographic camera: the corner lines are parallel (light_grid_geometry.h), the GPU's lists still the oracle's.
TEST_F(LightGridGpu, OrthographicListsEqualTheOracle) {
    Scene hall = hall_with_lights(1024, 44);
    hall.camera.orthographic = true;
    hall.camera.ortho_half_height = 0.3f * hall.bounds().radius();
    for (const char* mode : {"clustered-forward", "tiled-forward", "clustered-deferred", "tiled-deferred"}) {
        SCOPED_TRACE(std::string("orthographic ") + mode);
        const Culled c = cull(hall, mode, 320, 180);
        ASSERT_GT(total(c.cpu), c.tile_count) << "the lights must fill the lists";
        expect_matches_oracle(c);
    }
}

// Spot lights: the lists come from each cone's bounding sphere and then the cone test (lg_cone_overlaps_cell), the
// GPU's equal to the oracle's; and the cones list fewer lights than the same lights as full spheres would.
TEST_F(LightGridGpu, SpotListsEqualTheOracleAndAreShorterThanSpheres) {
    Scene hall = hall_with_lights(1024, 45);
    Scene as_points = hall;
    int i = 0;
    for (Light& l : hall.lights) {
        if (!l.local()) continue;
        l.type = Light::Type::Spot;
        const float a = 2.39996f * float(i++);  // every direction, and half angles from 10 to 70 degrees
        l.spot_axis = glm::normalize(glm::vec3(std::cos(a), -0.8f + 0.6f * std::sin(0.7f * a), std::sin(a)));
        l.outer_cone = glm::radians(10.0f + float(i % 7) * 10.0f);
        l.inner_cone = 0.5f * l.outer_cone;
    }
    for (const char* mode : {"clustered-forward", "tiled-forward", "clustered-deferred", "tiled-deferred"}) {
        SCOPED_TRACE(std::string("spots ") + mode);
        const Culled spots = cull(hall, mode, 320, 180);
        ASSERT_GT(total(spots.cpu), spots.tile_count) << "the lights must fill the lists";
        expect_matches_oracle(spots);
        const Culled spheres = cull(as_points, mode, 320, 180);
        EXPECT_LT(double(total(spots.cpu)), 0.7 * double(total(spheres.cpu)))
            << "cones: " << total(spots.cpu) << " entries, spheres: " << total(spheres.cpu);
        ::testing::Test::RecordProperty(std::string("entries_spots_vs_spheres_") + mode,
                                        std::to_string(total(spots.cpu)) + " / " + std::to_string(total(spheres.cpu)));
    }
}

// Lights around the eye: containing it, behind it, straddling the near plane, tiny and huge radii.
TEST_F(LightGridGpu, CameraInsideLights) {
    Scene hall = hall_with_lights(0, 1);
    const Camera& cam = hall.camera;
    const glm::vec3 forward = glm::normalize(cam.target - cam.eye);
    for (int i = 0; i < 300; ++i) {
        const float a = float(i) * 2.399f, r = 0.1f + 0.006f * float(i);
        Light l;
        l.position = cam.eye + forward * (float(i % 7) - 3.0f) * 0.3f +
                     glm::vec3(std::cos(a) * r, std::sin(a * 0.7f) * r, std::sin(a) * r);
        l.radius = i % 50 == 0 ? 30.0f : 0.02f + 0.01f * float(i % 100);
        l.color = glm::vec3(0.2f);
        hall.lights.push_back(l);
    }
    for (const char* mode : {"clustered-forward", "tiled-forward"}) {
        SCOPED_TRACE(mode);
        expect_matches_oracle(cull(hall, mode, 256, 144));
    }
}

}  // namespace
}  // namespace lucerna::test
