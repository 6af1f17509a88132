#version 330 core
// The cached UI layer has the viewport's size: one texel per pixel (nearest filtering).
// Drawn over ui_blit.vert.glsl's quads. The layer is looked up by the
// interpolated position, not gl_FragCoord: a window system framebuffer may be
// stored flipped, and only the position transform is guaranteed to flip with it
// (the layer was drawn through the same transform).
// It holds premultiplied colour; blending (ONE, ONE_MINUS_SRC_ALPHA) lays it over.
in vec2 v_uv;
uniform sampler2D u_layer;
out vec4 frag_color;

void main() {
    frag_color = texture(u_layer, v_uv);
}
