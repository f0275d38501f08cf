#pragma once
// CPU references for the image-based lighting tests: what the GPU's irradiance, pre-filtered radiance and DFG
// passes should produce, computed the slow, obvious way on equirectangular maps (scene/environment_source.hpp's
// direction convention).
#include <array>
#include <glm/glm.hpp>

#include "assets/hdr_image.hpp"

namespace lucerna::test {

// (SH9, what the irradiance was before the cube, kept to show what the cube gains.) 9 spherical-harmonic coefficients
// (bands 0..2, real SH, order: Y00, Y1-1, Y10, Y11, Y2-2, Y2-1, Y20, Y21, Y22) of the equirect map's radiance, each
// texel weighted by its exact solid angle ((cos theta0 - cos theta1) * dphi), directions from equirect_direction at the
// texel centre. The basis takes the world axes as they are, with no swap of Y and Z: Y1-1 = 0.488603 y, Y10 = 0.488603
// z, Y11 = 0.488603 x, Y2-2 = 1.092548 xy, Y2-1 = 1.092548 yz, Y20 = 0.315392 (3z^2 - 1), Y21 = 1.092548 xz, Y22 =
// 0.546274 (x^2 - y^2); Y00 = 0.282095.
std::array<glm::vec3, 9> sh9_project(const FloatImage& equirect);
// Irradiance / pi at unit normal n from those coefficients (Ramamoorthi & Hanrahan 2001: band factors pi, 2pi/3,
// pi/4, then / pi), i.e. in radiance units: a uniform map of 1 gives 1.
glm::vec3 sh9_irradiance(const std::array<glm::vec3, 9>& sh, glm::vec3 n);
// The same quantity by brute force: (1/pi) * sum over texels of L * max(0, n . w) * solid angle.
glm::vec3 irradiance_integral(const FloatImage& equirect, glm::vec3 n);
// Bilinear lookup of the map in direction d (wrapping in u, clamped in v).
glm::vec3 sample_equirect(const FloatImage& equirect, glm::vec3 d);
// The split-sum pre-filtered radiance (Karis 2013) at reflection direction R for perceptual roughness r (alpha = r*r):
// N = V = R, GGX importance-sampled half vectors (Hammersley points, `samples` of them), L = reflect(-V, H),
// sum of L(l) * NdotL over samples with NdotL > 0 divided by the sum of NdotL. Uses sample_equirect (no mip
// selection).
glm::vec3 prefiltered_reference(const FloatImage& equirect, glm::vec3 R, float roughness, int samples = 65536);
// Filament's DFG terms (Karis 2013 / Fdez-Aguera 2019 multiple scattering form) for N = (0,0,1),
// V = (sqrt(1-ndv^2), 0, ndv), alpha = roughness^2, GGX importance sampling of H: for each sample with NdotL > 0,
//   v = Vis(ndv, ndl, alpha) * ndl * vdh / ndh   with Vis the height-correlated Smith-GGX visibility
//   0.5 / (ndl*sqrt(ndv^2(1-a2)+a2) + ndv*sqrt(ndl^2(1-a2)+a2)), a2 = alpha^2
//   x += v * pow(1 - vdh, 5);  y += v;   and both times 4 / samples at the end.
// So the single-scattering specular albedo for F0 is mix(x, y, F0) and the energy compensation factor is
// 1 + F0 (1/y - 1).
glm::vec2 dfg_reference(float ndv, float roughness, int samples = 4096);

}  // namespace lucerna::test
