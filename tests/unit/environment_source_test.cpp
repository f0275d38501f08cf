// The built-in environment maps and the equirectangular direction convention (three.js's).
#include "scene/environment_source.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/gtc/constants.hpp>

#include "support/ibl_reference.hpp"

namespace lucerna {
namespace {

constexpr float kPi = glm::pi<float>();

float degrees_between(glm::vec3 a, glm::vec3 b) {
    a = glm::normalize(a), b = glm::normalize(b);  // atan2 keeps small angles accurate, unlike acos in float
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180.0f / kPi;
}

// Mean radiance of the rows above (top = true) or below the horizon.
glm::vec3 half_mean(const FloatImage& im, bool top) {
    glm::dvec3 sum(0.0);
    const int y0 = top ? 0 : im.height / 2, y1 = top ? im.height / 2 : im.height;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < im.width; ++x) sum += glm::dvec3(im.at(x, y));
    return glm::vec3(sum / double(im.width * (y1 - y0)));
}

TEST(EnvironmentSource, NamesRoundTrip) {
    for (BuiltinEnvironment e :
         {BuiltinEnvironment::None, BuiltinEnvironment::Uniform, BuiltinEnvironment::Studio, BuiltinEnvironment::Sky})
        EXPECT_EQ(builtin_environment(builtin_environment_name(e)), e);
    EXPECT_EQ(builtin_environment("studio"), BuiltinEnvironment::Studio);
    EXPECT_FALSE(builtin_environment("Studio"));
    EXPECT_FALSE(builtin_environment(""));
    EXPECT_FALSE(builtin_environment("sky.hdr"));
}

TEST(EnvironmentSource, SizesAndNone) {
    EXPECT_TRUE(make_builtin_environment(BuiltinEnvironment::None).empty());
    const FloatImage im = make_builtin_environment(BuiltinEnvironment::Uniform, 64);
    EXPECT_EQ(im.width, 64);
    EXPECT_EQ(im.height, 32);
    EXPECT_EQ(im.rgb.size(), 64u * 32u * 3u);
    EXPECT_EQ(make_builtin_environment(BuiltinEnvironment::Studio, 1).width, 4);
}

TEST(EnvironmentSource, UniformIsOneEverywhere) {
    const FloatImage im = make_builtin_environment(BuiltinEnvironment::Uniform, 128);
    for (float v : im.rgb) ASSERT_EQ(v, 1.0f);
}

TEST(EnvironmentSource, EquirectMatchesThreeJs) {
    EXPECT_NEAR(equirect_uv({1, 0, 0}).x, 0.5f, 1e-6f);
    EXPECT_NEAR(equirect_uv({1, 0, 0}).y, 0.5f, 1e-6f);
    EXPECT_NEAR(equirect_uv({0, 0, 1}).x, 0.75f, 1e-6f);
    EXPECT_NEAR(equirect_uv({0, 0, -1}).x, 0.25f, 1e-6f);
    EXPECT_NEAR(equirect_uv({0, 1, 0}).y, 0.0f, 1e-6f);
    EXPECT_NEAR(equirect_uv({0, -1, 0}).y, 1.0f, 1e-6f);
    // -X is the seam: u = 0 or 1.
    EXPECT_NEAR(std::fabs(equirect_uv({-1, 0, 0}).x - 0.5f), 0.5f, 1e-6f);
}

TEST(EnvironmentSource, EquirectDirectionInvertsUv) {
    for (float u = 0.01f; u < 1.0f; u += 0.049f)
        for (float v = 0.01f; v < 1.0f; v += 0.047f) {
            const glm::vec3 d = equirect_direction({u, v});
            EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
            const glm::vec2 back = equirect_uv(d);
            EXPECT_NEAR(back.x, u, 1e-4f) << u << "," << v;
            EXPECT_NEAR(back.y, v, 1e-4f) << u << "," << v;
            EXPECT_LT(degrees_between(equirect_direction(back), d), 0.01f);
        }
    EXPECT_LT(degrees_between(equirect_direction({0.5f, 0.5f}), {1, 0, 0}), 1e-3f);
    EXPECT_LT(degrees_between(equirect_direction({0.75f, 0.5f}), {0, 0, 1}), 1e-3f);
    EXPECT_LT(degrees_between(equirect_direction({0.25f, 0.5f}), {0, 0, -1}), 1e-3f);
    EXPECT_GT(equirect_direction({0.3f, 0.0f}).y, 0.99999f);
}

TEST(EnvironmentSource, SkyIsBrighterAboveAndItsSunIsWhereItSays) {
    const FloatImage sky = make_builtin_environment(BuiltinEnvironment::Sky, 1024);
    const glm::vec3 sun = builtin_sky_sun_direction();
    EXPECT_NEAR(glm::length(sun), 1.0f, 1e-5f);
    EXPECT_NEAR(std::asin(sun.y) * 180.0f / kPi, 35.0f, 1e-3f);
    EXPECT_NEAR(equirect_uv(sun).x, 2.0f / 3.0f, 1e-5f);
    EXPECT_GT(half_mean(sky, true).b, 2.0f * half_mean(sky, false).b);
    float best = -1.0f;
    glm::vec3 best_dir(0.0f);
    for (int y = 0; y < sky.height; ++y)
        for (int x = 0; x < sky.width; ++x) {
            const glm::vec3 c = sky.at(x, y);
            ASSERT_TRUE(std::isfinite(c.r + c.g + c.b) && c.r >= 0 && c.g >= 0 && c.b >= 0) << x << "," << y;
            if (c.g > best) {
                best = c.g;
                best_dir = equirect_direction({(x + 0.5f) / sky.width, (y + 0.5f) / sky.height});
            }
        }
    EXPECT_LT(degrees_between(best_dir, sun), 2.0f);
    // Zenith luminance about 0.25 (kSkyScale); the ground dim.
    const glm::vec3 zenith = test::sample_equirect(sky, {0, 1, 0});
    EXPECT_NEAR(0.2126f * zenith.r + 0.7152f * zenith.g + 0.0722f * zenith.b, 0.25f, 0.0125f);
    EXPECT_GT(zenith.b, zenith.r);  // blue
    const glm::vec3 ground = test::sample_equirect(sky, {0.3f, -1, 0.2f});
    EXPECT_NEAR(ground.g, 0.145f, 1e-6f);
}

TEST(EnvironmentSource, SkySunIsThreeTimesTheRestOnASurfaceFacingIt) {
    for (int width : {64, 512}) {
        const FloatImage sky = make_builtin_environment(BuiltinEnvironment::Sky, width);
        // The sun's share: everything within 4 degrees (+ the edge at the coarse width) of it, minus the sky there.
        const glm::vec3 sun = builtin_sky_sun_direction();
        double total = 0, disc = 0;
        for (int y = 0; y < sky.height; ++y) {
            const double t0 = kPi * y / sky.height, t1 = kPi * (y + 1) / sky.height;
            const double omega = (std::cos(t0) - std::cos(t1)) * 2.0 * kPi / sky.width;
            for (int x = 0; x < sky.width; ++x) {
                const glm::vec3 d = equirect_direction({(x + 0.5f) / sky.width, (y + 0.5f) / sky.height});
                const double w = std::max(0.0f, glm::dot(d, sun)) * omega;
                const glm::vec3 c = sky.at(x, y);
                const double l = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
                total += l * w;
                if (degrees_between(d, sun) < (width < 100 ? 8.0f : 2.5f)) disc += l * w;
            }
        }
        // The sun is 3/4 of the total; the disc region also holds a little sky, so its share is a bit over that.
        EXPECT_GT(disc / total, 0.75) << width;
        EXPECT_LT(disc / total, 0.78) << width;
        std::printf("sky %d wide: irradiance/pi facing the sun %.3f, within the disc %.1f%%; facing up %.3f\n", width,
                    total / kPi, 100.0 * disc / total, test::irradiance_integral(sky, {0, 1, 0}).g);
    }
}

TEST(EnvironmentSource, StudioIsGreyBrighterAboveAndExposedForAWhiteSurface) {
    const FloatImage studio = make_builtin_environment(BuiltinEnvironment::Studio, 1024);
    float brightest = 0.0f;
    for (int y = 0; y < studio.height; ++y)
        for (int x = 0; x < studio.width; ++x) {
            const glm::vec3 c = studio.at(x, y);
            ASSERT_NEAR(c.r, c.g, 0.01f * c.g);
            ASSERT_NEAR(c.b, c.g, 0.01f * c.g);
            brightest = std::max(brightest, c.g);
        }
    EXPECT_GT(brightest, 4.0f);
    EXPECT_LE(brightest, 8.5f);
    EXPECT_GT(half_mean(studio, true).g, 1.5f * half_mean(studio, false).g);
    EXPECT_NEAR(test::sample_equirect(studio, {0.2f, -1, 0.1f}).g, 0.15f, 1e-5f);
    const float up = test::irradiance_integral(studio, {0, 1, 0}).g;
    const float front = test::irradiance_integral(studio, {0, 0, 1}).g;
    const float down = test::irradiance_integral(studio, {0, -1, 0}).g;
    std::printf("studio irradiance/pi: up %.3f, front (+Z) %.3f, down %.3f\n", up, front, down);
    EXPECT_GT(up, 0.8f);
    EXPECT_LT(up, 1.5f);
    EXPECT_GT(front, 0.3f);
    EXPECT_LT(down, up);
}

}  // namespace
}  // namespace lucerna
