#version 330 core
// One direction of Luna's separable bilateral blur: 11 Gaussian taps (sigma
// 2.5, radius 5), keeping only the neighbours the frame's edge bits allow
// (see blur_mask.frag.glsl) and renormalising the kept weights. With COPY 1
// it unpacks the centre (an unblurred map for the lighting).
#include "ao_common.glsl"

// Packed access in R and G; B and A hold the texel's edge bits for the
// neighbours ahead (+x, +y), which every pass passes on unchanged.
uniform sampler2D u_input;
// DIRECTION (ivec2(1, 0), ivec2(0, 1) or ivec2(0)), AXIS (0 or 1) and COPY
// (0 or 1) are #defines, one program per direction: with constant offsets
// llvmpipe folds each tap's address arithmetic (a fifth of the blur's time).
// PACK_OUTPUT (1: the packed access and edge bits for the next pass; 0 for the
// last pass: plain access for the lighting) is a #define too: llvmpipe reloads
// a fragment-shader uniform lane by lane for every 8 pixels.
// BLUR_RADIUS taps each side (5: Luna's 11 taps; gtao's narrow kernel needs 3).
const float weights[2 * BLUR_RADIUS + 1] = BLUR_WEIGHTS;  // constant indices after unrolling

out vec4 o_access;

// A texel's edge bits along this pass's axis (bit k - 1: the neighbour k ahead passes).
uint edge_bits(vec4 texel) {
    return uint(texel[2 + AXIS] * 255.0 + 0.5);
}

void main() {
    ivec2 centre = ivec2(gl_FragCoord.xy);
    vec4 c = texelFetch(u_input, centre, 0);
#if COPY
    o_access = vec4(unpack_access(c));
#else
    uint ahead_bits = edge_bits(c);
    float sum = weights[BLUR_RADIUS] * unpack_access(c);
    float total = weights[BLUR_RADIUS];
    for (int k = 1; k <= BLUR_RADIUS; ++k) {
        // The neighbour k ahead: this texel's own bit. No clamping: a tap off
        // the map has no bit, and an RGBA8 fetch off the map still reads a
        // finite value, which weighs 0.
        vec4 ahead = texelFetch(u_input, centre + k * DIRECTION, 0);
        float w = (ahead_bits & (1u << uint(k - 1))) != 0u ? weights[BLUR_RADIUS + k] : 0.0;
        sum += w * unpack_access(ahead);
        total += w;
        // The neighbour k behind tested the same pair: its bit k - 1. Off the
        // map its bits mean nothing, so the position decides first.
        vec4 behind = texelFetch(u_input, centre - k * DIRECTION, 0);
        bool kept = centre[AXIS] >= k && (edge_bits(behind) & (1u << uint(k - 1))) != 0u;
        float wb = kept ? weights[BLUR_RADIUS - k] : 0.0;
        sum += wb * unpack_access(behind);
        total += wb;
    }
    float access = sum / total;
#if PACK_OUTPUT
    o_access = vec4(pack16(access / ACCESS_RANGE), c.zw);
#else
    o_access = vec4(access);
#endif
#endif
}
