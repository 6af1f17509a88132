#version 330 core
// Separable bilateral blur of the AO map (Luna's SsaoBlur): 11 Gaussian taps
// along u_direction; a neighbour counts only when its normal is within
// acos(0.8) of the centre's and its view depth within 0.2, and the kept
// weights are renormalised. One fetch per tap: the AO texel carries its own
// normal and depth, which the output passes on unchanged.
#include "ao_common.glsl"

uniform sampler2D u_input;
uniform ivec2 u_direction;
uniform float u_weights[11];
uniform float u_normal_threshold;  // 0.8
uniform float u_depth_threshold;   // 0.2

out vec4 o_ao;

void main() {
    ivec2 centre = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_input, 0) - 1;
    vec4 c = texelFetch(u_input, centre, 0);
    vec3 cn = decode_normal(c.xy);
    float total = u_weights[5];
    float sum = total * c.w;
    for (int i = -5; i <= 5; ++i) {
        if (i == 0) continue;
        vec4 s = texelFetch(u_input, clamp(centre + i * u_direction, ivec2(0), last), 0);
        if (dot(decode_normal(s.xy), cn) >= u_normal_threshold
                && abs(s.z - c.z) <= u_depth_threshold) {
            float w = u_weights[i + 5];
            sum += w * s.w;
            total += w;
        }
    }
    o_ao = vec4(c.xyz, sum / total);
}
