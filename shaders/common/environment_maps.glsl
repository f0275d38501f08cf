// What the environment's pre-computation shaders share (env_*.comp, background.frag): the equirectangular mapping,
// cube-map face directions, and GGX importance sampling. The conventions are docs/environment.md's.
const float ENV_PI = 3.14159265358979;

// three.js's equirectangular mapping: +Y up, u = 0.5 + atan(z, x) / 2pi, v from the top row (the zenith).
vec2 equirect_uv(vec3 d) {
    return vec2(0.5 + atan(d.z, d.x) / (2.0 * ENV_PI), 0.5 - asin(clamp(d.y, -1.0, 1.0)) / ENV_PI);
}

vec3 equirect_direction(vec2 uv) {
    float phi = (uv.x - 0.5) * 2.0 * ENV_PI, theta = uv.y * ENV_PI;  // theta from the zenith
    return vec3(cos(phi) * sin(theta), cos(theta), sin(phi) * sin(theta));
}

// The direction through (s, t) in [0, 1]^2 of cube face `face` (+X, -X, +Y, -Y, +Z, -Z), as GL's cube lookup reads it
// (OpenGL 4.5, table 8.19): t grows with the image row.
vec3 cube_direction(int face, vec2 st) {
    vec2 c = st * 2.0 - 1.0;
    vec3 d;
    if (face == 0) d = vec3(1.0, -c.y, -c.x);
    else if (face == 1) d = vec3(-1.0, -c.y, c.x);
    else if (face == 2) d = vec3(c.x, 1.0, c.y);
    else if (face == 3) d = vec3(c.x, -1.0, -c.y);
    else if (face == 4) d = vec3(c.x, -c.y, 1.0);
    else d = vec3(-c.x, -c.y, -1.0);
    return normalize(d);
}

// The i-th of n Hammersley points.
vec2 hammersley(uint i, uint n) { return vec2((float(i) + 0.5) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10); }

// A GGX half vector (alpha = roughness^2) around +Z for the point xi, distributed as D(h) (h . z).
vec3 ggx_half_vector(vec2 xi, float alpha) {
    float phi = 2.0 * ENV_PI * xi.x;
    float cos_theta = sqrt((1.0 - xi.y) / (1.0 + (alpha * alpha - 1.0) * xi.y));
    float sin_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
    return vec3(cos(phi) * sin_theta, sin(phi) * sin_theta, cos_theta);
}

// `v` (around +Z) turned into the frame around unit n.
vec3 around(vec3 v, vec3 n) {
    vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(up, n));
    vec3 b = cross(n, t);
    return t * v.x + b * v.y + n * v.z;
}

float ggx_distribution(float ndh, float alpha) {
    float a2 = alpha * alpha;
    float d = ndh * ndh * (a2 - 1.0) + 1.0;
    return a2 / (ENV_PI * d * d);
}
