#version 330 core
// Edge test of Luna's bilateral blur, done once per frame instead of once per
// blur pass: the guide (normal, view depth) does not change between the blur
// iterations, so neither does which neighbours a tap may use.
//
// The test of a pair of texels (normals' dot >= 0.8, view depths within 0.2)
// is symmetric, so each texel tests only the five neighbours ahead of it on
// each axis (+x and +y): bit k - 1 says whether the neighbour k texels ahead
// passes. A blur tap k texels behind reads the same bit from the texel it
// fetches anyway (see blur.frag.glsl). That halves this pass's fetches and
// spares the blur passes a mask fetch.
//
// Output: the AO map texel with its edge bits added, in the layout the blur
// reads: the packed access in R and G (copied), the +x bits in B and the +y
// bits in A. RGBA8 throughout (see ao_common.glsl for why).
#include "ao_common.glsl"

uniform sampler2D u_guide;
uniform sampler2D u_access;        // the AO pass's packed access
// NORMAL_THRESHOLD (0.8) and DEPTH_THRESHOLD (0.2) are #defines: llvmpipe
// reloads a fragment-shader uniform lane by lane, and these ten tests are
// most of the pass.

out vec4 o_access;

// AXIS is 0 (x) or 1 (y), a constant after inlining: only that coordinate
// moves, so only it is clamped and tested against the map (llvmpipe does not
// work out that the other one stays put).
uint forward_bits(ivec2 centre, int axis, vec4 c, ivec2 last) {
    uint bits = 0u;
    for (int k = 1; k <= 5; ++k) {
        int moved = centre[axis] + k;
        ivec2 at = centre;
        at[axis] = min(moved, last[axis]);
        vec4 s = unpack_guide(texelFetch(u_guide, at, 0));
        // A neighbour off the map gets no bit.
        bool same = moved <= last[axis] && dot(s.xyz, c.xyz) >= NORMAL_THRESHOLD
                    && abs(s.w - c.w) <= DEPTH_THRESHOLD;
        bits |= same ? (1u << uint(k - 1)) : 0u;
    }
    return bits;
}

void main() {
    ivec2 centre = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_guide, 0) - 1;
    vec4 c = unpack_guide(texelFetch(u_guide, centre, 0));
    vec2 access = texelFetch(u_access, centre, 0).xy;
    o_access = vec4(access, vec2(float(forward_bits(centre, 0, c, last)),
                                 float(forward_bits(centre, 1, c, last))) / 255.0);
}
