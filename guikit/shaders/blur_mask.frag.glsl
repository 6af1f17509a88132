#version 330 core
// Edge test of Luna's bilateral blur, done once per frame instead of once per
// blur pass: the guide (normal, view depth) does not change between the blur
// iterations, so neither does which neighbours a tap may use. Bit i + 5
// (i = -5..5) says whether the neighbour i texels away horizontally passes
// (normals' dot >= 0.8, view depths within 0.2; the centre always does); bits
// 11 + i + 5 do the same vertically. The 22 bits go out in R, G and B of an
// RGBA8 texel (see ao_common.glsl for why RGBA8).
#include "ao_common.glsl"

uniform sampler2D u_guide;
uniform float u_normal_threshold;  // 0.8
uniform float u_depth_threshold;   // 0.2

out vec4 o_mask;

// AXIS is 0 (x) or 1 (y), a constant after inlining: only that coordinate
// moves, so only it is clamped and tested against the map (llvmpipe does not
// work out that the other one stays put).
uint edge_bits(ivec2 centre, int axis, vec4 c, ivec2 last) {
    // No "continue" for i = 0 (the centre passes its own test anyway): a loop
    // without one unrolls, which llvmpipe runs several times faster.
    uint bits = 0u;
    for (int i = -5; i <= 5; ++i) {
        int moved = centre[axis] + i;
        ivec2 at = centre;
        at[axis] = clamp(moved, 0, last[axis]);
        vec4 s = unpack_guide(texelFetch(u_guide, at, 0));
        // A tap off the map gets no bit: the blur then need not clamp its fetches.
        bool inside = moved >= 0 && moved <= last[axis];
        bool same = inside && dot(s.xyz, c.xyz) >= u_normal_threshold
                    && abs(s.w - c.w) <= u_depth_threshold;
        bits |= same ? (1u << uint(i + 5)) : 0u;
    }
    return bits;
}

void main() {
    ivec2 centre = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_guide, 0) - 1;
    vec4 c = unpack_guide(texelFetch(u_guide, centre, 0));
    uint bits = edge_bits(centre, 0, c, last) | (edge_bits(centre, 1, c, last) << 11u);
    o_mask = vec4(float(bits & 255u), float((bits >> 8u) & 255u), float(bits >> 16u), 255.0)
             / 255.0;
}
