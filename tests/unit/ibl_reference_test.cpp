// The CPU references of the image-based lighting tests checked against what they must give: the white furnace, SH9
// against brute-force integration, and the DFG terms' known limits.
#include "support/ibl_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "scene/environment_source.hpp"

namespace lucerna {
namespace {

// Directions spread over the sphere (a Fibonacci lattice).
std::vector<glm::vec3> sphere_directions(int n) {
    std::vector<glm::vec3> out;
    const float golden = 3.14159265f * (3.0f - std::sqrt(5.0f));
    for (int i = 0; i < n; ++i) {
        const float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(n), r = std::sqrt(1.0f - y * y);
        out.push_back({r * std::cos(golden * float(i)), y, r * std::sin(golden * float(i))});
    }
    return out;
}

TEST(IblReference, UniformMapGivesOneEverywhere) {
    const FloatImage uniform = make_builtin_environment(BuiltinEnvironment::Uniform, 256);
    const auto sh = test::sh9_project(uniform);
    EXPECT_NEAR(sh[0].r, 0.282095f * 4.0f * 3.14159265f, 1e-3f);
    for (int i = 1; i < 9; ++i) EXPECT_NEAR(sh[i].g, 0.0f, 2e-3f) << i;
    for (const glm::vec3 n : sphere_directions(40)) {
        const glm::vec3 a = test::sh9_irradiance(sh, n), b = test::irradiance_integral(uniform, n);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(a[c], 1.0f, 0.005f);
            EXPECT_NEAR(b[c], 1.0f, 0.005f);
        }
        EXPECT_NEAR(test::sample_equirect(uniform, n).g, 1.0f, 1e-6f);
    }
}

TEST(IblReference, Sh9MatchesTheIntegralOnTheSky) {
    // The sun is nearly a directional light, which nine coefficients only band-limit: R&H's clamped cosine in bands
    // 0..2 is 1/4 + c/2 + 5/32 (3c^2 - 1) for c = cos(angle to the light), which is off by up to 3/32 of the
    // light's peak (at c = 0, the terminator). The sun gives 3/4 of the peak irradiance, so SH9's error reaches
    // 3/4 * 3/32 = 7.0% of the peak; per normal it is large only where little light arrives.
    const FloatImage sky = make_builtin_environment(BuiltinEnvironment::Sky, 256);
    const auto sh = test::sh9_project(sky);
    float peak = 0.0f, worst = 0.0f, worst_relative = 0.0f, worst_lit = 0.0f;
    for (const glm::vec3 n : sphere_directions(200)) peak = std::max(peak, test::irradiance_integral(sky, n).g);
    for (const glm::vec3 n : sphere_directions(200)) {
        const glm::vec3 a = test::sh9_irradiance(sh, n), b = test::irradiance_integral(sky, n);
        for (int c = 0; c < 3; ++c) {
            const float error = std::fabs(a[c] - b[c]);
            worst = std::max(worst, error / peak);
            worst_relative = std::max(worst_relative, error / b[c]);
            if (b.g > 0.5f * peak) worst_lit = std::max(worst_lit, error / b[c]);
        }
    }
    std::printf(
        "SH9 vs integral on the sky, 200 normals: worst error %.2f%% of the peak irradiance/pi (%.2f); "
        "relative to the normal's own: %.1f%%, %.1f%% where it is over half the peak\n",
        100.0f * worst, peak, 100.0f * worst_relative, 100.0f * worst_lit);
    EXPECT_LT(worst, 0.075f);
    EXPECT_LT(worst_lit, 0.065f);
}

TEST(IblReference, Sh9OfASingleTexelSpotIsTheClampedCosineLobe) {
    // One bright texel at the zenith: the integral is cos(theta) * L * omega / pi above the horizon, and SH9 is
    // R&H's band-limited version of it (exact at the light, within 0.1 of its peak elsewhere).
    FloatImage spot = make_builtin_environment(BuiltinEnvironment::Uniform, 64);
    for (float& v : spot.rgb) v = 0.0f;
    for (int x = 0; x < spot.width; ++x) spot.rgb[std::size_t(x) * 3 + 1] = 100.0f;
    const auto sh = test::sh9_project(spot);
    const float peak = test::irradiance_integral(spot, {0, 1, 0}).g;
    EXPECT_GT(peak, 0.0f);
    EXPECT_NEAR(test::irradiance_integral(spot, {0, -1, 0}).g, 0.0f, 1e-6f);
    for (const glm::vec3 n : sphere_directions(30))
        EXPECT_NEAR(test::sh9_irradiance(sh, n).g, test::irradiance_integral(spot, n).g, 0.1f * peak);
}

TEST(IblReference, SampleEquirectIsBilinearAndWraps) {
    FloatImage im;
    im.width = 4;
    im.height = 2;
    im.rgb.assign(4 * 2 * 3, 0.0f);
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 2; ++y) im.rgb[(std::size_t(y) * 4 + x) * 3] = float(x);
    // Texel centres give their value; halfway between the last and first column of a row, the mean (wrapping).
    EXPECT_NEAR(test::sample_equirect(im, equirect_direction({1.5f / 4, 0.25f})).r, 1.0f, 1e-4f);
    EXPECT_NEAR(test::sample_equirect(im, equirect_direction({2.0f / 4, 0.25f})).r, 1.5f, 1e-4f);
    EXPECT_NEAR(test::sample_equirect(im, equirect_direction({0.0f, 0.25f})).r, 1.5f, 1e-4f);
    EXPECT_NEAR(test::sample_equirect(im, equirect_direction({0.999f, 0.25f})).r, 3.0f * 0.504f, 1e-3f);
    // Clamped at the poles: rows above the first are the first.
    EXPECT_NEAR(test::sample_equirect(im, equirect_direction({1.5f / 4, 0.1f})).r, 1.0f, 1e-4f);
}

TEST(IblReference, PrefilteredUniformIsOneAndSmoothRoughnessIsTheMirror) {
    const FloatImage uniform = make_builtin_environment(BuiltinEnvironment::Uniform, 64);
    for (float r : {0.0f, 0.3f, 1.0f}) {
        const glm::vec3 p = test::prefiltered_reference(uniform, glm::normalize(glm::vec3(0.3f, 0.5f, -0.8f)), r, 4096);
        EXPECT_NEAR(p.g, 1.0f, 1e-4f) << r;
    }
    const FloatImage sky = make_builtin_environment(BuiltinEnvironment::Sky, 256);
    const glm::vec3 d = glm::normalize(glm::vec3(-0.4f, 0.6f, 0.2f));
    const glm::vec3 mirror = test::prefiltered_reference(sky, d, 0.0f, 64), direct = test::sample_equirect(sky, d);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mirror[c], direct[c], 1e-4f * direct[c]);
    // Rough reflection towards the sun takes in less of its peak than a mirror would.
    const glm::vec3 sun = builtin_sky_sun_direction();
    EXPECT_LT(test::prefiltered_reference(sky, sun, 0.5f, 4096).g, test::sample_equirect(sky, sun).g);
}

TEST(IblReference, DfgLimits) {
    const glm::vec2 smooth = test::dfg_reference(1.0f, 0.05f);
    const glm::vec2 mid = test::dfg_reference(0.5f, 0.5f);
    const glm::vec2 rough = test::dfg_reference(0.5f, 1.0f);
    const glm::vec2 grazing = test::dfg_reference(0.05f, 1.0f);
    std::printf(
        "DFG (x, y): ndv 1 r 0.05 (%.4f, %.4f); ndv 0.5 r 0.5 (%.4f, %.4f); ndv 0.5 r 1 (%.4f, %.4f); "
        "ndv 0.05 r 1 (%.4f, %.4f)\n",
        smooth.x, smooth.y, mid.x, mid.y, rough.x, rough.y, grazing.x, grazing.y);
    EXPECT_NEAR(smooth.y, 1.0f, 0.01f);
    EXPECT_NEAR(smooth.x, 0.0f, 0.001f);  // (1 - vdh)^5 is ~0 when V = N and H ~ N
    float previous = 2.0f;
    for (float r : {0.05f, 0.25f, 0.5f, 0.75f, 1.0f}) {
        const glm::vec2 v = test::dfg_reference(0.5f, r);
        EXPECT_LT(v.y, previous + 1e-4f) << r;
        previous = v.y;
        EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
        EXPECT_GE(v.x, 0.0f);
        EXPECT_LE(v.x + v.y, 1.5f);
    }
    // Single-scattering GGX keeps under half the energy at roughness 1 (Kulla & Conty 2017 show the same loss):
    // 0.451 at ndv 0.5, which the brute-force integral below confirms.
    EXPECT_NEAR(rough.y, 0.451f, 0.01f);
    for (float ndv : {0.0f, 1e-3f, 0.2f, 1.0f})
        for (float r : {0.0f, 0.02f, 1.0f}) {
            const glm::vec2 v = test::dfg_reference(ndv, r, 256);
            EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y)) << ndv << " " << r;
        }
}

// The DFG integrals again by brute force, no importance sampling: a midpoint grid over the hemisphere of L in
// (cos theta, phi), integrating D * Vis * NdotL (and times (1 - VdotH)^5), with D the GGX distribution.
glm::vec2 dfg_brute_force(float ndv, float roughness) {
    const double a = double(roughness) * roughness, a2 = a * a, pi = 3.14159265358979;
    const glm::dvec3 v(std::sqrt(1.0 - double(ndv) * ndv), 0.0, ndv);
    constexpr int kSteps = 1000;
    double x = 0.0, y = 0.0;
    for (int i = 0; i < kSteps; ++i)
        for (int j = 0; j < kSteps; ++j) {
            const double z = (i + 0.5) / kSteps, phi = 2.0 * pi * (j + 0.5) / kSteps, s = std::sqrt(1.0 - z * z);
            const glm::dvec3 l(s * std::cos(phi), s * std::sin(phi), z), h = glm::normalize(l + v);
            const double ndh = h.z, vdh = glm::dot(v, h), ndl = z, nv = ndv;
            const double d = a2 / (pi * std::pow(ndh * ndh * (a2 - 1.0) + 1.0, 2.0));
            const double vis =
                0.5 / (ndl * std::sqrt(nv * nv * (1.0 - a2) + a2) + nv * std::sqrt(ndl * ndl * (1.0 - a2) + a2));
            const double f = d * vis * ndl * (2.0 * pi / (double(kSteps) * kSteps));  // d omega = dz dphi
            x += f * std::pow(1.0 - vdh, 5.0);
            y += f;
        }
    return glm::vec2(float(x), float(y));
}

TEST(IblReference, DfgMatchesBruteForce) {
    for (float ndv : {0.1f, 0.5f, 0.9f})
        for (float r : {0.5f, 0.75f, 1.0f}) {
            const glm::vec2 sampled = test::dfg_reference(ndv, r), brute = dfg_brute_force(ndv, r);
            EXPECT_NEAR(sampled.y, brute.y, 0.01f * brute.y) << ndv << " " << r;
            EXPECT_NEAR(sampled.x, brute.x, 0.002f + 0.03f * brute.x) << ndv << " " << r;
        }
}

}  // namespace
}  // namespace lucerna
