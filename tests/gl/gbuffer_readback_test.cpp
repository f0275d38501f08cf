// The G-buffer as the GPU wrote it: a deferred plane with a known material is rendered, the targets are read back,
// and the bytes are decoded on the CPU with docs/gbuffer.md's layout. Shininess must come back within half a 16-bit
// step (2048 / 65535 / 2), albedo and specular as their sRGB bytes, the normal within 0.01 degrees.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>

#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"

namespace lucerna::test {
namespace {

glm::dvec3 decode_octahedral(glm::dvec2 e) {
    const glm::dvec2 f = e * 2.0 - 1.0;
    glm::dvec3 n(f, 1.0 - std::abs(f.x) - std::abs(f.y));
    const double t = std::clamp(-n.z, 0.0, 1.0);
    n.x -= t * (n.x >= 0.0 ? 1.0 : -1.0);
    n.y -= t * (n.y >= 0.0 ? 1.0 : -1.0);
    return glm::normalize(n);
}

class GBufferReadback : public GlTest {
protected:
    // Renders a camera-facing plane in deferred mode and returns the centre pixel of each G-buffer target.
    struct Texel {
        std::uint8_t albedo[4], specular[4];
        std::uint16_t normal[2];
    };
    Texel render_plane(const Material& m) {
        Scene scene = single_mesh_scene("gbuffer_readback", make_plane(4.0f, 4.0f, m));
        RenderSettings settings;
        settings.mode = ModeOverride::AllDeferred;
        render(scene, camera_looking_at_origin(4.0f), settings, 32, 32);
        const GBuffer& g = renderer().gbuffer();
        Texel t{};
        std::vector<std::uint8_t> rgba(32 * 32 * 4);
        std::vector<std::uint16_t> rg(32 * 32 * 2);
        const std::size_t centre = 16 * 32 + 16;
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glGetTextureImage(g.geometry().color(0).id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(rgba.size()), rgba.data());
        std::copy_n(rgba.data() + centre * 4, 4, t.albedo);
        glGetTextureImage(g.geometry().color(1).id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(rgba.size()), rgba.data());
        std::copy_n(rgba.data() + centre * 4, 4, t.specular);
        glGetTextureImage(g.geometry().color(2).id(), 0, GL_RG, GL_UNSIGNED_SHORT, GLsizei(rg.size() * 2), rg.data());
        std::copy_n(rg.data() + centre * 2, 2, t.normal);
        return t;
    }
};

TEST_F(GBufferReadback, MaterialAndNormalComeBackAsWritten) {
    for (float shininess : {1.0f, 8.0f, 32.0f, 96.078431f, 500.0f, 2047.5f}) {
        Material m{.name = "probe", .diffuse = {0.5f, 0.25f, 0.75f}, .specular = {0.2f, 0.4f, 0.6f}};
        m.shininess = shininess;
        const Texel t = render_plane(m);
        const double decoded = (double(t.albedo[3]) * 256.0 + double(t.specular[3])) / 65535.0 * 2048.0;
        EXPECT_NEAR(decoded, shininess, 2048.0 / 65535.0 / 2 + 1e-6) << "shininess " << shininess;
        // Colours are stored sRGB-encoded (SRGB8_ALPHA8 targets): the bytes are the encoded linear values.
        EXPECT_NEAR(t.albedo[0], to_srgb_byte(0.5), 1);
        EXPECT_NEAR(t.albedo[1], to_srgb_byte(0.25), 1);
        EXPECT_NEAR(t.albedo[2], to_srgb_byte(0.75), 1);
        EXPECT_NEAR(t.specular[0], to_srgb_byte(0.2), 1);
        EXPECT_NEAR(t.specular[2], to_srgb_byte(0.6), 1);
        const glm::dvec3 n = decode_octahedral(glm::dvec2(t.normal[0], t.normal[1]) / 65535.0);
        EXPECT_LT(glm::degrees(std::acos(std::clamp(n.z, -1.0, 1.0))), 0.01) << n.x << " " << n.y << " " << n.z;
    }
}

}  // namespace
}  // namespace lucerna::test
