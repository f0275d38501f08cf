// Precision of the octahedral normal encoding of shaders/common/gbuffer.glsl, measured on the GPU with the real
// encode_normal / decode_normal over 200,000 directions, stored in an image of the normal target's format (RG16,
// and RG8 for comparison): the numbers stated in docs/gbuffer.md. The G-buffer a deferred frame writes is read
// back in tests/gl/gbuffer_readback_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <random>

#include "core/paths.hpp"
#include "gl/buffer.hpp"
#include "gl/program.hpp"
#include "gl/shader_source.hpp"
#include "support/gl_fixture.hpp"

namespace lucerna::test {
namespace {

class GBufferEncoding : public GlTest {
protected:
    // Every direction encoded, stored as `format` (GL_RG16 or GL_RG8), decoded: the decoded normals.
    static std::vector<glm::vec4> round_trip(const std::vector<glm::vec4>& directions, GLenum format) {
        const char* qualifier = format == GL_RG16 ? "GBUFFER_NORMAL_FORMAT rg16" : "GBUFFER_NORMAL_FORMAT rg8";
        const gl::Program program = gl::Program::build(
            {gl::load_shader_source(shader_dir(), LUCERNA_SOURCE_DIR "/tests/gl/gbuffer_encoding.comp",
                                    GL_COMPUTE_SHADER, {qualifier})
                 .stage},
            "gbuffer encoding test");
        const auto count = GLsizei(directions.size());
        const GLsizei rows = (count + 511) / 512;
        GLuint image = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &image);
        glTextureStorage2D(image, 1, format, 512, rows);
        gl::Buffer in(directions.size() * sizeof(glm::vec4), directions.data(), GL_DYNAMIC_STORAGE_BIT, "directions");
        gl::Buffer out(directions.size() * sizeof(glm::vec4), nullptr, GL_DYNAMIC_STORAGE_BIT, "decoded");
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 10, in.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 11, out.id());
        glBindImageTexture(0, image, 0, GL_FALSE, 0, GL_READ_WRITE, format);
        program.use();
        program.set("u_count", unsigned(count));
        for (int pass = 0; pass < 2; ++pass) {
            program.set("u_pass", pass);
            glDispatchCompute(GLuint((count + 63) / 64), 1, 1);
            glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        }
        std::vector<glm::vec4> decoded(directions.size());
        glGetNamedBufferSubData(out.id(), 0, GLsizeiptr(decoded.size() * sizeof(glm::vec4)), decoded.data());
        glUseProgram(0);
        glDeleteTextures(1, &image);
        return decoded;
    }

    static double max_error_degrees(GLenum format) {
        std::mt19937 rng(1);
        std::normal_distribution<double> g;
        std::vector<glm::vec4> directions;
        for (int i = 0; i < 200000; ++i)
            directions.emplace_back(glm::vec3(glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)))), 0.0f);
        const std::vector<glm::vec4> decoded = round_trip(directions, format);
        double worst = 0.0;
        for (std::size_t i = 0; i < directions.size(); ++i) {
            // atan2 of |a x b| and a . b: exact for small angles (acos of a float dot product is not).
            const glm::dvec3 a{glm::vec3(directions[i])}, d{glm::vec3(decoded[i])};
            worst = std::max(worst, glm::degrees(std::atan2(glm::length(glm::cross(a, d)), glm::dot(a, d))));
        }
        return worst;
    }
};

TEST_F(GBufferEncoding, OctahedralNormal16BitErrorIsBelowOneHundredthOfADegree) {
    const double error = max_error_degrees(GL_RG16);
    RecordProperty("max_error_degrees_16bit", std::to_string(error));
    EXPECT_LT(error, 0.01);
}

TEST_F(GBufferEncoding, OctahedralNormal8BitWouldBeAboutOneDegree) {
    // Why RG16 and not RG8: 8 bits per component give ~1 degree, visible in tight highlights.
    const double error = max_error_degrees(GL_RG8);
    EXPECT_GT(error, 0.3);
    EXPECT_LT(error, 2.0);
}

TEST_F(GBufferEncoding, AxisNormalsRoundTripExactly) {
    const std::vector<glm::vec4> axes = {{0, 0, 1, 0}, {0, 0, -1, 0}, {1, 0, 0, 0}, {0, -1, 0, 0}};
    const std::vector<glm::vec4> decoded = round_trip(axes, GL_RG16);
    for (std::size_t i = 0; i < axes.size(); ++i)
        EXPECT_NEAR(glm::dot(glm::vec3(axes[i]), glm::vec3(decoded[i])), 1.0f, 1e-6f) << i;
}

}  // namespace
}  // namespace lucerna::test
