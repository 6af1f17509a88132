#version 330 core
// A full-viewport triangle for compositing a cached UI layer; no vertex data.
// The layer is looked up by the interpolated position, not gl_FragCoord: a window
// system framebuffer may be stored flipped, and only the position transform is
// guaranteed to flip with it (the layer was drawn through the same transform).
out vec2 v_uv;

void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_uv = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
