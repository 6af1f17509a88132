#version 330 core
// One direction of Luna's separable bilateral blur: 11 Gaussian taps (sigma
// 2.5, radius 5), keeping only the neighbours the frame's edge mask allows
// (see blur_mask.frag.glsl) and renormalising the kept weights. With
// DIRECTION (0, 0) and COPY 1 it copies the centre (used to unpack an unblurred map).
#include "ao_common.glsl"

uniform sampler2D u_input;        // packed access (RGBA8)
uniform sampler2D u_mask;         // packed edge bits (RGBA8)
// DIRECTION (ivec2(1, 0), ivec2(0, 1) or ivec2(0)), MASK_SHIFT (0 for horizontal,
// 11 for vertical) and COPY (0 or 1) are #defines, one program per direction:
// with constant offsets llvmpipe folds each tap's address arithmetic (a fifth
// of the blur's time).
uniform bool u_pack_output;       // false for the last pass: plain access for the lighting
const float weights[11] = BLUR_WEIGHTS;  // a #define: constant indices after unrolling

out vec4 o_access;

void main() {
    ivec2 centre = ivec2(gl_FragCoord.xy);
    uvec3 m = uvec3(texelFetch(u_mask, centre, 0).rgb * 255.0 + 0.5);
    uint mask = (m.r | (m.g << 8u) | (m.b << 16u)) >> uint(MASK_SHIFT);
#if COPY
    mask = 2047u;  // a copy: every tap is the centre
#endif
    float sum = 0.0;
    float total = 0.0;
    for (int i = -5; i <= 5; ++i) {
        // No clamping: the mask has no bit for a tap off the map, and an RGBA8
        // fetch off the map still reads a finite value, which weighs 0.
        // A test of a constant bit and a select: one operation fewer than
        // shifting the bit down and converting it to a float weight.
        float w = (mask & (1u << uint(i + 5))) != 0u ? weights[i + 5] : 0.0;
        vec4 s = texelFetch(u_input, centre + i * DIRECTION, 0);
        sum += w * unpack_access(s);
        total += w;
    }
    float access = sum / total;
    o_access = u_pack_output ? pack_access(access) : vec4(access);
}
