// The picture's perceptual luma, once per pixel, for FXAA (fxaa.frag reads each pixel's luma up to 20 times): the
// picture is read through its sRGB decode, luma taken back to a perceptual scale (FXAA's thresholds were made for
// gamma-encoded values) and stored in an R8 target.
#include "common/bindings.h"

layout(binding = UNIT_PICTURE) uniform sampler2D u_picture;

layout(location = 0) out float o_luma;

void main() {
    o_luma = sqrt(dot(texelFetch(u_picture, ivec2(gl_FragCoord.xy), 0).rgb, vec3(0.299, 0.587, 0.114)));
}
