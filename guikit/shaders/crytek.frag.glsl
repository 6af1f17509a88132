#version 330 core
// The original Crytek-style SSAO: depth buffer only. Sample points fill a
// sphere about p; a point counts as hidden when the visible surface at its
// pixel lies in front of it (by more than epsilon) and within the radius of p
// in depth (the range check). A flat surface hides half the sphere, so the
// access is 2 x the visible fraction, clamped: 1 on open ground, about 0.5 in a
// right-angled corner, like uniform hemisphere AO.
#include "ao_common.glsl"

in vec2 v_uv;

uniform sampler2D u_normal_map;   // only passed through, for the blur's edge test
uniform sampler2D u_depth_map;
uniform sampler2D u_random_map;
uniform mat4 u_proj;
uniform mat4 u_inv_proj;
uniform mat4 u_proj_tex;
const vec3 offsets[14] = OFFSETS;  // with SAMPLE_COUNT, a #define (see ssao.frag.glsl)
uniform float u_radius;
uniform float u_epsilon;
uniform float u_power;
uniform vec2 u_far_fade;

layout(location = 0) out vec4 o_access;
layout(location = 1) out vec4 o_guide;

void main() {
    vec2 uv;
    vec3 n, p;
    if (!ao_pixel(u_normal_map, u_depth_map, v_uv, u_proj, u_inv_proj, uv, n, p)) {
        o_access = pack_access(1.0);
        o_guide = pack_guide(n, SKY_DEPTH);
        return;
    }
    float pz = p.z;
    // Unlike Luna's SSAO the random vector is normalised here: reflecting about
    // a longer or shorter vector would push samples out of the sphere, where the
    // range check drops them.
    vec3 random_vec = normalize(2.0 * textureLod(u_random_map, 4.0 * v_uv, 0.0).rgb - 1.0);
    float hidden = 0.0;
    for (int i = 0; i < SAMPLE_COUNT; ++i) {
        vec3 q = p + u_radius * reflect(offsets[i], random_vec);
        vec4 q_tex = u_proj_tex * vec4(q, 1.0);
        float rz = view_z(depth_at(u_depth_map, q_tex.xy / q_tex.w), u_proj);
        float in_range = step(abs(rz - pz), u_radius);
        hidden += step(u_epsilon, rz - q.z) * in_range;
    }
    float access = clamp(2.0 * (1.0 - hidden / float(SAMPLE_COUNT)), 0.0, 1.0);
    access = mix(access, 1.0, smoothstep(u_far_fade.x, u_far_fade.y, -pz));
    o_access = pack_access(pow(access, u_power));
    o_guide = pack_guide(n, -pz);
}
