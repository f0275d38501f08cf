// One triangle covering the screen (no vertex buffer), on the far plane: with depth test GREATER against the scene's
// depth it reaches only the pixels that geometry covers (the compose pass), so its cost follows coverage.
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
}
