// The 9 real spherical-harmonic basis functions of bands 0..2 at unit direction d, in the order Y00, Y1-1, Y10, Y11,
// Y2-2, Y2-1, Y20, Y21, Y22: env_sh.comp projects the environment on them and common/environment.glsl evaluates the
// irradiance with them (tests/support/ibl_reference.cpp is their CPU twin).
void sh9_basis(vec3 d, out float b[9]) {
    b[0] = 0.282095;
    b[1] = 0.488603 * d.y;
    b[2] = 0.488603 * d.z;
    b[3] = 0.488603 * d.x;
    b[4] = 1.092548 * d.x * d.y;
    b[5] = 1.092548 * d.y * d.z;
    b[6] = 0.315392 * (3.0 * d.z * d.z - 1.0);
    b[7] = 1.092548 * d.x * d.z;
    b[8] = 0.546274 * (d.x * d.x - d.y * d.y);
}
