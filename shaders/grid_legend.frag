// The light-grid heat map's legend (view gridlights), drawn over the whole picture along its bottom edge, so it shows
// whatever the scene covers: the colour bar of light_count_color from 0 to 32 lights (its saturation), a white tick
// every 8 lights, and the numbers above the ticks in a 3x5 pixel font, on a dark band.
#include "common/debug_views.glsl"

layout(location = 0) out vec4 o_color;

const float BAR = 12.0;    // bar height, pixels
const float SCALE = 2.0;   // font pixels per glyph pixel
const float LABEL_Y = BAR + 3.0;
const float BAND = LABEL_Y + 5.0 * SCALE + 3.0;  // the dark band behind the numbers

// Digits 0-9, 3 columns x 5 rows, row 0 (top) in the highest bits, the left column the highest of its row.
const uint DIGITS[10] = uint[10](0x7b6fu, 0x2c97u, 0x73e7u, 0x73cfu, 0x5bc9u, 0x79cfu, 0x79efu, 0x7249u, 0x7befu,
                                 0x7bcfu);

// Whether glyph pixel (x, y) of the number `value` (1 or 2 digits), laid out from `origin` (its bottom-left), is set.
bool number_pixel(uint value, vec2 origin, vec2 p) {
    uint digits = value >= 10u ? 2u : 1u;
    vec2 q = (p - origin) / SCALE;
    if (q.x < 0.0 || q.y < 0.0 || q.y >= 5.0 || q.x >= float(digits * 4u) - 1.0) return false;
    uint index = uint(q.x) / 4u, column = uint(q.x) % 4u;
    if (column == 3u) return false;  // the gap between digits
    uint digit = digits == 2u && index == 0u ? value / 10u : value % 10u;
    uint row = 4u - uint(q.y);  // q.y counts up from the bottom, rows down from the top
    return ((DIGITS[digit] >> ((4u - row) * 3u + (2u - column))) & 1u) != 0u;
}

void main() {
    vec2 p = gl_FragCoord.xy;
    float width = u_viewport.x;
    if (p.y >= BAND) discard;
    float t = p.x * u_viewport.z;  // 0..1 across the picture = 0..32 lights
    if (p.y < BAR) {
        bool tick = abs(fract(t * 4.0 + 0.5) - 0.5) * width * 0.25 < 1.0;
        o_color = vec4(tick ? vec3(1.0) : srgb_to_linear(light_count_color(uint(t * 32.0 + 0.5))), 1.0);
        return;
    }
    vec3 c = srgb_to_linear(vec3(0.08));
    for (uint k = 0u; k <= 4u; ++k) {
        uint value = k * 8u;
        float glyphs = value >= 10u ? 7.0 : 3.0;
        float x = clamp(float(k) * 0.25 * width - 0.5 * glyphs * SCALE, 1.0, width - glyphs * SCALE - 1.0);
        if (number_pixel(value, vec2(x, LABEL_Y), p)) c = vec3(1.0);
    }
    o_color = vec4(c, 1.0);
}
