#include "support/ibl_reference.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

#include "scene/environment_source.hpp"

namespace lucerna::test {

namespace {

constexpr double kPi = glm::pi<double>();

double row_solid_angle(int y, int width, int height) {
    const double t0 = kPi * y / height, t1 = kPi * (y + 1) / height;
    return (std::cos(t0) - std::cos(t1)) * 2.0 * kPi / width;
}

glm::vec3 texel_direction(const FloatImage& image, int x, int y) {
    return equirect_direction({(float(x) + 0.5f) / float(image.width), (float(y) + 0.5f) / float(image.height)});
}

std::array<float, 9> sh_basis(glm::vec3 d) {
    const float x = d.x, y = d.y, z = d.z;
    return {0.282095f,
            0.488603f * y,
            0.488603f * z,
            0.488603f * x,
            1.092548f * x * y,
            1.092548f * y * z,
            0.315392f * (3.0f * z * z - 1.0f),
            1.092548f * x * z,
            0.546274f * (x * x - y * y)};
}

// Hammersley point i of n: (i / n, the bit-reversed i).
glm::vec2 hammersley(std::uint32_t i, std::uint32_t n) {
    std::uint32_t bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return {float(i) / float(n), float(bits) * 2.3283064365386963e-10f};
}

// A GGX-distributed half vector around +Z (pdf D(h) cos theta_h).
glm::vec3 importance_sample_ggx(glm::vec2 u, float alpha) {
    const float phi = 2.0f * glm::pi<float>() * u.x;
    const float cos_theta = std::sqrt((1.0f - u.y) / (1.0f + (alpha * alpha - 1.0f) * u.y));
    const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
    return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

}  // namespace

std::array<glm::vec3, 9> sh9_project(const FloatImage& equirect) {
    std::array<glm::dvec3, 9> sum{};
    for (int y = 0; y < equirect.height; ++y) {
        const double omega = row_solid_angle(y, equirect.width, equirect.height);
        for (int x = 0; x < equirect.width; ++x) {
            const glm::dvec3 l = glm::dvec3(equirect.at(x, y)) * omega;
            const std::array<float, 9> basis = sh_basis(texel_direction(equirect, x, y));
            for (int i = 0; i < 9; ++i) sum[i] += l * double(basis[i]);
        }
    }
    std::array<glm::vec3, 9> sh;
    for (int i = 0; i < 9; ++i) sh[i] = glm::vec3(sum[i]);
    return sh;
}

glm::vec3 sh9_irradiance(const std::array<glm::vec3, 9>& sh, glm::vec3 n) {
    // A_l / pi for the clamped cosine's bands 0, 1, 2.
    constexpr float kBand[9] = {1.0f, 2.0f / 3.0f, 2.0f / 3.0f, 2.0f / 3.0f, 0.25f, 0.25f, 0.25f, 0.25f, 0.25f};
    const std::array<float, 9> basis = sh_basis(n);
    glm::vec3 e(0.0f);
    for (int i = 0; i < 9; ++i) e += sh[i] * (kBand[i] * basis[i]);
    return e;
}

glm::vec3 irradiance_integral(const FloatImage& equirect, glm::vec3 n) {
    glm::dvec3 sum(0.0);
    for (int y = 0; y < equirect.height; ++y) {
        const double omega = row_solid_angle(y, equirect.width, equirect.height);
        for (int x = 0; x < equirect.width; ++x) {
            const float cosine = glm::dot(n, texel_direction(equirect, x, y));
            if (cosine > 0.0f) sum += glm::dvec3(equirect.at(x, y)) * (double(cosine) * omega);
        }
    }
    return glm::vec3(sum / kPi);
}

glm::vec3 sample_equirect(const FloatImage& equirect, glm::vec3 d) {
    const glm::vec2 uv = equirect_uv(d);
    const float px = uv.x * float(equirect.width) - 0.5f, py = uv.y * float(equirect.height) - 0.5f;
    const float fx0 = std::floor(px), fy0 = std::floor(py);
    const float tx = px - fx0, ty = py - fy0;
    auto wrap = [&](int x) { return ((x % equirect.width) + equirect.width) % equirect.width; };
    auto clamp_y = [&](int y) { return std::clamp(y, 0, equirect.height - 1); };
    const int x0 = wrap(int(fx0)), x1 = wrap(int(fx0) + 1), y0 = clamp_y(int(fy0)), y1 = clamp_y(int(fy0) + 1);
    const glm::vec3 top = glm::mix(equirect.at(x0, y0), equirect.at(x1, y0), tx);
    const glm::vec3 bottom = glm::mix(equirect.at(x0, y1), equirect.at(x1, y1), tx);
    return glm::mix(top, bottom, ty);
}

glm::vec3 prefiltered_reference(const FloatImage& equirect, glm::vec3 R, float roughness, int samples) {
    const glm::vec3 n = glm::normalize(R);
    // An orthonormal frame around N (= V = R).
    const glm::vec3 helper = std::fabs(n.z) < 0.999f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    const glm::vec3 tx = glm::normalize(glm::cross(helper, n)), ty = glm::cross(n, tx);
    const float alpha = roughness * roughness;
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (int i = 0; i < samples; ++i) {
        const glm::vec3 h_local = importance_sample_ggx(hammersley(std::uint32_t(i), std::uint32_t(samples)), alpha);
        const glm::vec3 h = tx * h_local.x + ty * h_local.y + n * h_local.z;
        const glm::vec3 l = 2.0f * glm::dot(n, h) * h - n;
        const float ndl = glm::dot(n, l);
        if (ndl <= 0.0f) continue;
        sum += glm::dvec3(sample_equirect(equirect, l)) * double(ndl);
        weight += ndl;
    }
    return weight > 0.0 ? glm::vec3(sum / weight) : sample_equirect(equirect, n);
}

glm::vec2 dfg_reference(float ndv, float roughness, int samples) {
    const glm::vec3 v(std::sqrt(std::max(0.0f, 1.0f - ndv * ndv)), 0.0f, ndv);
    const float alpha = roughness * roughness, a2 = alpha * alpha;
    double x = 0.0, y = 0.0;
    for (int i = 0; i < samples; ++i) {
        const glm::vec3 h = importance_sample_ggx(hammersley(std::uint32_t(i), std::uint32_t(samples)), alpha);
        const float vdh = glm::dot(v, h);
        const glm::vec3 l = 2.0f * vdh * h - v;
        const float ndl = l.z, ndh = h.z;
        if (ndl <= 0.0f) continue;
        const float vis =
            0.5f / (ndl * std::sqrt(ndv * ndv * (1.0f - a2) + a2) + ndv * std::sqrt(ndl * ndl * (1.0f - a2) + a2));
        const double s = double(vis) * ndl * std::max(vdh, 0.0f) / ndh;
        x += s * std::pow(1.0 - std::max(vdh, 0.0f), 5.0);
        y += s;
    }
    return glm::vec2(glm::dvec2(x, y) * (4.0 / samples));
}

}  // namespace lucerna::test
