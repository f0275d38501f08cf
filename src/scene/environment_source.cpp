#include "scene/environment_source.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace lucerna {

namespace {

constexpr float kPi = glm::pi<float>();

float radians(float degrees) {
    return degrees * kPi / 180.0f;
}

float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

float luminance(glm::vec3 c) {
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

// Exact solid angle of the texels of row y (all texels of a row are the same): (cos theta0 - cos theta1) * dphi.
double row_solid_angle(int y, int width, int height) {
    const double pi = glm::pi<double>(), t0 = pi * y / height, t1 = pi * (y + 1) / height;
    return (std::cos(t0) - std::cos(t1)) * 2.0 * pi / width;
}

// Fills a width x width/2 map from radiance(direction) at the texel centres.
template <class F>
FloatImage fill(int width, F radiance) {
    FloatImage image;
    image.width = width;
    image.height = width / 2;
    image.rgb.resize(std::size_t(image.width) * image.height * 3);
    float* p = image.rgb.data();
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x, p += 3) {
            const glm::vec3 c = radiance(
                equirect_direction({(float(x) + 0.5f) / float(width), (float(y) + 0.5f) / float(image.height)}));
            p[0] = c.r, p[1] = c.g, p[2] = c.b;
        }
    return image;
}

// ---- studio ----

// A rectangle of the plane tangent to the unit sphere at `centre` (so it looks like a flat panel seen from the
// centre of the room), half sizes in that plane, with edges softened over `soft` of the half size.
struct Panel {
    glm::vec3 centre, right, up;
    float half_right, half_up, radiance;
};

Panel make_panel(glm::vec3 centre, glm::vec3 right_hint, float half_right, float half_up, float radiance) {
    centre = glm::normalize(centre);
    const glm::vec3 right = glm::normalize(right_hint - glm::dot(right_hint, centre) * centre);
    return {centre, right, glm::cross(right, centre), half_right, half_up, radiance};
}

float panel_mask(const Panel& panel, glm::vec3 d, float blur) {
    const float c = glm::dot(d, panel.centre);
    if (c <= 0.05f) return 0.0f;
    const glm::vec3 p = d / c;  // where d meets the panel's plane
    // Edges at least 10% of the size wide, wider when a texel is coarser (no hard, aliased steps at low resolution).
    auto edge = [&](float t, float half) {
        const float s = std::max(0.1f, 1.5f * blur / half);
        return 1.0f - smoothstep(1.0f - s, 1.0f + s, std::fabs(t) / half);
    };
    return edge(glm::dot(p, panel.right), panel.half_right) * edge(glm::dot(p, panel.up), panel.half_up);
}

// Irradiance / pi, measured at 1024 x 512 (tests/unit/environment_source_test.cpp prints it): 1.13 on a surface
// facing +Y, 0.67 facing +Z, 0.15 facing the floor. So a white Lambertian surface lit from above renders at about its
// albedo without tone mapping.
FloatImage make_studio(int width) {
    const float blur = kPi / float(width / 2);  // a texel's angular height
    const Panel panels[] = {
        make_panel({0, 1, 0}, {1, 0, 0}, 0.35f, 0.25f, 4.0f),          // overhead softbox, wide along X
        make_panel({-1, 0.6f, 1}, {1, 0, 1}, 0.25f, 0.35f, 6.0f),      // key: front-left, upright
        make_panel({0.6f, 0.5f, -1}, {1, 0, 0.6f}, 0.12f, 0.3f, 6.0f)  // rim: behind-right, a tall strip
    };
    return fill(width, [&](glm::vec3 d) {
        // Floor 0.15 rising through a soft skirting edge to walls of 0.3 at the horizon, 0.45 at the ceiling.
        const float edge = std::max(radians(2.0f), 1.5f * blur);
        const float wall = 0.3f + 0.15f * std::max(d.y, 0.0f);
        float l = 0.15f + (wall - 0.15f) * smoothstep(-edge, edge, std::asin(std::clamp(d.y, -1.0f, 1.0f)));
        for (const Panel& panel : panels) l += panel.radiance * panel_mask(panel, d, blur);
        return glm::vec3(l);
    });
}

// ---- sky ----

// A. J. Preetham, P. Shirley, B. Smits, "A Practical Analytic Model for Daylight", SIGGRAPH 1999: the Perez et al.
// sky luminance distribution F(theta, gamma) = (1 + A e^(B / cos theta)) (1 + C e^(D gamma) + E cos^2 gamma), with
// the paper's coefficients for Y, x and y as linear functions of turbidity T (its appendix A.2) and its zenith
// values; each quantity is zenith * F(theta, gamma) / F(0, theta_s). theta: a direction's angle from the zenith,
// gamma: its angle from the sun, theta_s: the sun's angle from the zenith.
constexpr float kTurbidity = 3.0f;
constexpr float kSunElevationDegrees = 35.0f, kSunAzimuthDegrees = 60.0f;
// The sun's colour (luminance 1): warm white, the colour of direct sunlight at this elevation rather than Preetham's
// spectral sun model, which this map does not need.
constexpr glm::vec3 kSunColor(1.0f, 0.94f, 0.84f);
constexpr glm::vec3 kGround(0.16f, 0.145f, 0.13f);
// Irradiance of the sun on a surface facing it over that of everything else on the same surface.
constexpr float kSunToSkyIrradiance = 3.0f;

struct Perez {
    float a, b, c, d, e;
    float operator()(float cos_theta, float gamma, float cos_gamma) const {
        return (1.0f + a * std::exp(b / cos_theta)) * (1.0f + c * std::exp(d * gamma) + e * cos_gamma * cos_gamma);
    }
};

struct PreethamSky {
    Perez perez_Y, perez_x, perez_y;
    float zenith_x, zenith_y;
    float norm_Y, norm_x, norm_y;  // zenith value / F(0, theta_s); Y's zenith normalised to 1
    glm::vec3 sun;

    explicit PreethamSky(glm::vec3 sun_direction) : sun(sun_direction) {
        const float t = kTurbidity;
        perez_Y = {0.1787f * t - 1.4630f, -0.3554f * t + 0.4275f, -0.0227f * t + 5.3251f, 0.1206f * t - 2.5771f,
                   -0.0670f * t + 0.3703f};
        perez_x = {-0.0193f * t - 0.2592f, -0.0665f * t + 0.0008f, -0.0004f * t + 0.2125f, -0.0641f * t - 0.8989f,
                   -0.0033f * t + 0.0452f};
        perez_y = {-0.0167f * t - 0.2608f, -0.0950f * t + 0.0092f, -0.0079f * t + 0.2102f, -0.0441f * t - 1.6537f,
                   -0.0109f * t + 0.0529f};
        const float ts = std::acos(std::clamp(sun.y, -1.0f, 1.0f));
        const float ts2 = ts * ts, ts3 = ts2 * ts, t2 = t * t;
        zenith_x = (0.00166f * ts3 - 0.00375f * ts2 + 0.00209f * ts) * t2 +
                   (-0.02903f * ts3 + 0.06377f * ts2 - 0.03202f * ts + 0.00394f) * t +
                   (0.11693f * ts3 - 0.21196f * ts2 + 0.06052f * ts + 0.25886f);
        zenith_y = (0.00275f * ts3 - 0.00610f * ts2 + 0.00317f * ts) * t2 +
                   (-0.04214f * ts3 + 0.08970f * ts2 - 0.04153f * ts + 0.00516f) * t +
                   (0.15346f * ts3 - 0.26756f * ts2 + 0.06670f * ts + 0.26688f);
        // The paper's zenith luminance (kcd/m^2) only sets the scale, which is normalised away: the zenith is Y = 1.
        const float cos_ts = std::cos(ts);
        norm_Y = 1.0f / perez_Y(1.0f, ts, cos_ts);
        norm_x = zenith_x / perez_x(1.0f, ts, cos_ts);
        norm_y = zenith_y / perez_y(1.0f, ts, cos_ts);
    }

    // Linear sRGB radiance of the sky in direction d (d.y >= 0).
    glm::vec3 operator()(glm::vec3 d) const {
        const float cos_theta = std::max(d.y, 1e-3f);  // the horizon: e^(B / cos theta) -> 0 (B < 0)
        const float cos_gamma = std::clamp(glm::dot(d, sun), -1.0f, 1.0f), gamma = std::acos(cos_gamma);
        const float Y = norm_Y * perez_Y(cos_theta, gamma, cos_gamma);
        const float x = norm_x * perez_x(cos_theta, gamma, cos_gamma);
        const float y = norm_y * perez_y(cos_theta, gamma, cos_gamma);
        // xyY -> XYZ -> linear sRGB (D65 primaries, IEC 61966-2-1).
        const float X = x * Y / y, Z = (1.0f - x - y) * Y / y;
        const glm::vec3 rgb(3.2404542f * X - 1.5371385f * Y - 0.4985314f * Z,
                            -0.9692660f * X + 1.8760108f * Y + 0.0415560f * Z,
                            0.0556434f * X - 0.2040259f * Y + 1.0572252f * Z);
        return glm::max(rgb, glm::vec3(0.0f));
    }
};

// The sky's zenith radiance: with the sun, a surface facing up then gets irradiance / pi of about 1.1, as under the
// studio, so switching between the two needs no exposure change.
constexpr float kSkyScale = 0.25f;

FloatImage make_sky(int width) {
    const glm::vec3 sun = builtin_sky_sun_direction();
    const PreethamSky sky(sun);
    const float blur = kPi / float(width / 2);
    const float horizon_edge = std::max(radians(0.5f), 1.5f * blur);
    // The disc's edge: smooth over at least a texel, so a coarse map still has some texel on the sun.
    const float sun_radius = radians(kBuiltinSkySunRadiusDegrees), sun_edge = std::max(radians(0.25f), blur);
    auto sun_mask = [&](glm::vec3 d) {
        const float gamma = std::acos(std::clamp(glm::dot(d, sun), -1.0f, 1.0f));
        return 1.0f - smoothstep(sun_radius - sun_edge, sun_radius + sun_edge, gamma);
    };
    // The sun's radiance comes out about a quarter of 7300 (luminance) at 1024 x 512.
    FloatImage image = fill(width, [&](glm::vec3 d) {
        const float elevation = std::asin(std::clamp(d.y, -1.0f, 1.0f));
        const float t = smoothstep(-horizon_edge, horizon_edge, elevation);
        if (t <= 0.0f) return kGround;
        // Within the horizon's soft edge the sky is taken at the horizon.
        return glm::mix(kGround, kSkyScale * sky(glm::normalize(glm::vec3(d.x, std::max(d.y, 0.0f), d.z))), t);
    });
    // The sun's radiance from the map as sampled: its irradiance on a surface facing it is kSunToSkyIrradiance times
    // that of the rest (in luminance), at any width.
    const glm::vec3 sun_color = kSunColor / luminance(kSunColor);
    double rest = 0.0, disc = 0.0;
    std::vector<float> mask(std::size_t(image.width) * image.height);
    for (int y = 0; y < image.height; ++y) {
        const double omega = row_solid_angle(y, image.width, image.height);
        for (int x = 0; x < image.width; ++x) {
            const glm::vec3 d =
                equirect_direction({(float(x) + 0.5f) / float(image.width), (float(y) + 0.5f) / float(image.height)});
            const double cosine = std::max(0.0f, glm::dot(d, sun)) * omega;
            const std::size_t i = std::size_t(y) * image.width + x;
            mask[i] = sun_mask(d);
            rest += luminance(image.at(x, y)) * cosine;
            disc += mask[i] * cosine;
        }
    }
    const glm::vec3 sun_radiance = sun_color * float(kSunToSkyIrradiance * rest / disc);
    for (std::size_t i = 0; i < mask.size(); ++i)
        if (mask[i] > 0.0f)
            for (int c = 0; c < 3; ++c) image.rgb[i * 3 + c] += mask[i] * sun_radiance[c];
    return image;
}

}  // namespace

std::optional<BuiltinEnvironment> builtin_environment(std::string_view name) {
    for (BuiltinEnvironment e :
         {BuiltinEnvironment::None, BuiltinEnvironment::Uniform, BuiltinEnvironment::Studio, BuiltinEnvironment::Sky})
        if (name == builtin_environment_name(e)) return e;
    return std::nullopt;
}

const char* builtin_environment_name(BuiltinEnvironment e) {
    switch (e) {
        case BuiltinEnvironment::None:
            return "none";
        case BuiltinEnvironment::Uniform:
            return "uniform";
        case BuiltinEnvironment::Studio:
            return "studio";
        case BuiltinEnvironment::Sky:
            return "sky";
    }
    return "none";
}

FloatImage make_builtin_environment(BuiltinEnvironment e, int width) {
    width = std::max(width, 4);
    switch (e) {
        case BuiltinEnvironment::None:
            return {};
        case BuiltinEnvironment::Uniform:
            return fill(width, [](glm::vec3) { return glm::vec3(1.0f); });
        case BuiltinEnvironment::Studio:
            return make_studio(width);
        case BuiltinEnvironment::Sky:
            return make_sky(width);
    }
    return {};
}

glm::vec3 builtin_sky_sun_direction() {
    const float elevation = radians(kSunElevationDegrees), azimuth = radians(kSunAzimuthDegrees);
    return {std::cos(elevation) * std::cos(azimuth), std::sin(elevation), std::cos(elevation) * std::sin(azimuth)};
}

glm::vec2 equirect_uv(glm::vec3 direction) {
    const glm::vec3 d = glm::normalize(direction);
    return {0.5f + std::atan2(d.z, d.x) / (2.0f * kPi), 0.5f - std::asin(std::clamp(d.y, -1.0f, 1.0f)) / kPi};
}

glm::vec3 equirect_direction(glm::vec2 uv) {
    const float azimuth = (uv.x - 0.5f) * 2.0f * kPi, elevation = (0.5f - uv.y) * kPi;
    const float r = std::cos(elevation);
    return glm::normalize(glm::vec3(r * std::cos(azimuth), std::sin(elevation), r * std::sin(azimuth)));
}

}  // namespace lucerna
