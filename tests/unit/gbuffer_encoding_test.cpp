// Precision of the octahedral normal encoding, measured on a CPU copy of shaders/common/gbuffer.glsl's formulas over
// 200,000 directions (the numbers stated in docs/gbuffer.md). What the G-buffer really holds is read back from the
// GPU in tests/gl/gbuffer_readback_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <random>

namespace {

glm::dvec2 oct_sign(glm::dvec2 v) {
    return {v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0};
}

glm::dvec2 encode_normal(glm::dvec3 n) {
    n /= std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
    glm::dvec2 p = n.z >= 0.0 ? glm::dvec2(n) : (1.0 - glm::abs(glm::dvec2(n.y, n.x))) * oct_sign(glm::dvec2(n));
    return p * 0.5 + 0.5;
}

glm::dvec3 decode_normal(glm::dvec2 e) {
    glm::dvec2 f = e * 2.0 - 1.0;
    glm::dvec3 n(f, 1.0 - std::abs(f.x) - std::abs(f.y));
    const double t = std::clamp(-n.z, 0.0, 1.0);
    const glm::dvec2 s = oct_sign(glm::dvec2(n));
    n.x -= t * s.x;
    n.y -= t * s.y;
    return glm::normalize(n);
}

// UNORM storage with `bits` bits per component, as the RG16 target does.
glm::dvec2 quantize(glm::dvec2 v, int bits) {
    const double m = double((1 << bits) - 1);
    return glm::round(glm::clamp(v, 0.0, 1.0) * m) / m;
}

double max_error_degrees(int bits) {
    std::mt19937 rng(1);
    std::normal_distribution<double> g;
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        const glm::dvec3 n = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
        const glm::dvec3 d = decode_normal(quantize(encode_normal(n), bits));
        worst = std::max(worst, glm::degrees(std::acos(std::clamp(glm::dot(n, d), -1.0, 1.0))));
    }
    return worst;
}

TEST(GBufferEncoding, OctahedralNormal16BitErrorIsBelowOneHundredthOfADegree) {
    const double error = max_error_degrees(16);
    RecordProperty("max_error_degrees_16bit", std::to_string(error));
    EXPECT_LT(error, 0.01);
}

TEST(GBufferEncoding, OctahedralNormal8BitWouldBeAboutOneDegree) {
    // Why RG16 and not RG8: 8 bits per component give ~1 degree, visible in tight highlights.
    const double error = max_error_degrees(8);
    EXPECT_GT(error, 0.3);
    EXPECT_LT(error, 2.0);
}

TEST(GBufferEncoding, AxisNormalsRoundTripExactly) {
    for (glm::dvec3 n : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0)}) {
        const glm::dvec3 d = decode_normal(quantize(encode_normal(n), 16));
        EXPECT_NEAR(glm::dot(n, d), 1.0, 1e-9);
    }
}

}  // namespace
