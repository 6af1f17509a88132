#version 330 core
// One direction of Luna's separable bilateral blur: 11 Gaussian taps (sigma
// 2.5, radius 5), keeping only the neighbours the frame's edge mask allows
// (see blur_mask.frag.glsl) and renormalising the kept weights.

uniform sampler2D u_input;        // access, R16
uniform usampler2D u_mask;
uniform ivec2 u_direction;        // (1, 0) or (0, 1)
uniform int u_mask_shift;         // 0 for horizontal, 16 for vertical
uniform float u_weights[11];

out vec4 o_access;

void main() {
    ivec2 centre = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_input, 0) - 1;
    uint mask = texelFetch(u_mask, centre, 0).r >> uint(u_mask_shift);
    float sum = 0.0;
    float total = 0.0;
    for (int i = -5; i <= 5; ++i) {
        float w = ((mask >> uint(i + 5)) & 1u) != 0u ? u_weights[i + 5] : 0.0;
        sum += w * texelFetch(u_input, clamp(centre + i * u_direction, ivec2(0), last), 0).r;
        total += w;
    }
    o_access = vec4(sum / total);
}
