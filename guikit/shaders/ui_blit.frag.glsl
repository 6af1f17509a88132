#version 330 core
// The cached UI layer has the viewport's size and orientation, so pixel = texel.
// It holds premultiplied colour; blending (ONE, ONE_MINUS_SRC_ALPHA) lays it over.
// (texture() with nearest filtering is faster than texelFetch on llvmpipe.)
uniform sampler2D u_layer;
uniform vec2 u_scale;  // 1 / layer size
out vec4 frag_color;

void main() {
    frag_color = texture(u_layer, gl_FragCoord.xy * u_scale);
}
