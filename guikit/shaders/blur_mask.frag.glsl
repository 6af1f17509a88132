#version 330 core
// Edge test of Luna's bilateral blur, done once per frame instead of once per
// blur pass: the guide (normal, view depth) does not change between the blur
// iterations, so neither does which neighbours a tap may use. Bit i + 5
// (i = -5..5, i != 0) is set when the neighbour i texels away horizontally
// passes (normals' dot >= 0.8, view depths within 0.2); bits 16 + i + 5 do the
// same vertically. Bit 5 / 21 (the centre) is always set.

uniform sampler2D u_guide;
uniform float u_normal_threshold;  // 0.8
uniform float u_depth_threshold;   // 0.2

out uint o_mask;

uint edge_bits(ivec2 centre, ivec2 direction, vec4 c, ivec2 last) {
    uint bits = 1u << 5u;
    for (int i = -5; i <= 5; ++i) {
        if (i == 0) continue;
        vec4 s = texelFetch(u_guide, clamp(centre + i * direction, ivec2(0), last), 0);
        bool same = dot(s.xyz, c.xyz) >= u_normal_threshold
                    && abs(s.w - c.w) <= u_depth_threshold;
        bits |= same ? (1u << uint(i + 5)) : 0u;
    }
    return bits;
}

void main() {
    ivec2 centre = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_guide, 0) - 1;
    vec4 c = texelFetch(u_guide, centre, 0);
    o_mask = edge_bits(centre, ivec2(1, 0), c, last)
             | (edge_bits(centre, ivec2(0, 1), c, last) << 16u);
}
