#version 330 core
// Deferred lighting: one triangle over the viewport at the far plane (depth
// 1). Drawn with depth test GREATER over the normal pass's depth it passes
// only where geometry is (stored depth below 1), and llvmpipe drops every
// block of sky before the fragment shader runs.
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(corner * 2.0 - 1.0, 1.0, 1.0);
}
