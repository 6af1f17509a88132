#version 330 core
// The cached UI layer has the viewport's size: one texel per pixel (nearest filtering).
// It holds premultiplied colour; blending (ONE, ONE_MINUS_SRC_ALPHA) lays it over.
in vec2 v_uv;
uniform sampler2D u_layer;
out vec4 frag_color;

void main() {
    frag_color = texture(u_layer, v_uv);
}
