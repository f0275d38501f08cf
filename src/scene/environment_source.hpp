#pragma once
// Environment maps generated in code (equirectangular, linear radiance), so image-based lighting works with no asset
// file: a white furnace, a grey studio with softboxes and a Preetham daylight sky with a sun.
#include <glm/glm.hpp>
#include <optional>
#include <string_view>

#include "assets/hdr_image.hpp"

namespace lucerna {

enum class BuiltinEnvironment { None, Uniform, Studio, Sky };

// "none", "uniform", "studio", "sky"; nullopt for anything else.
std::optional<BuiltinEnvironment> builtin_environment(std::string_view name);
const char* builtin_environment_name(BuiltinEnvironment e);

// An equirectangular map, width x width/2 (width is raised to at least 4), linear radiance; for None an empty image.
//   uniform: radiance exactly 1 everywhere (the white furnace test).
//   studio:  a neutral grey room (walls and ceiling 0.3..0.45, floor 0.15) with three soft rectangular panels of
//            radiance 4..6: an overhead softbox, a key panel front-left (a camera on +Z looking at -Z sees it on its
//            left), a rim strip behind-right. Irradiance / pi on a surface facing +Y is 1.13.
//   sky:     Preetham et al. 1999 clear sky, turbidity 3, its zenith luminance normalised to 0.25, with a sun disc (see
//            below) and a constant dim, slightly warm ground (0.16, 0.145, 0.13) below the horizon.
FloatImage make_builtin_environment(BuiltinEnvironment e, int width = 1024);

// The built-in sky's sun: 35 degrees above the horizon at azimuth 60 degrees from +X towards +Z (u = 2/3): it lights
// the faces a camera on +Z sees, from its right. Unit length, pointing towards the sun.
glm::vec3 builtin_sky_sun_direction();
// The sun disc's angular radius. Its radiance is set so that its irradiance on a surface facing it is 3x that of the
// rest of the map (sky and ground) on the same surface, whatever the map's width.
constexpr float kBuiltinSkySunRadiusDegrees = 1.5f;

// The direction convention, the same as three.js's equirectangular maps: +Y up, row 0 is the zenith, and a unit
// direction d maps to u = 0.5 + atan2(d.z, d.x) / (2 pi) (0..1 left to right), v_top = 0.5 - asin(d.y) / pi (0 top
// .. 1 bottom). Texel (x, y) of a W x H map has its centre at ((x + 0.5) / W, (y + 0.5) / H).
glm::vec2 equirect_uv(glm::vec3 direction);  // returns (u, v_top)
glm::vec3 equirect_direction(glm::vec2 uv);  // inverse, unit length

}  // namespace lucerna
