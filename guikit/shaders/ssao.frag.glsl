#version 330 core
// Luna's SSAO (DirectX 12 book, chapter 21), in OpenGL's view space (looking
// down -z). Writes access ^ power and the blur's guide (normal, view depth).
#include "ao_common.glsl"

in vec2 v_uv;

uniform sampler2D u_normal_map;   // full size, view-space normals, nearest
uniform sampler2D u_depth_map;    // full size, depth buffer, nearest, white border
uniform sampler2D u_random_map;   // 256x256 random vectors in [0, 1], linear, repeat
uniform mat4 u_proj;
uniform mat4 u_inv_proj;
// SAMPLE_COUNT (1..14) and OFFSETS (Luna's 14 vectors) come as #defines: with
// constants the sample loop unrolls, which llvmpipe runs about 30% faster.
const vec3 offsets[14] = OFFSETS;
uniform float u_radius;
uniform float u_fade_start;
uniform float u_fade_end;
uniform float u_epsilon;
uniform float u_power;
uniform vec2 u_far_fade;          // view depths where AO starts and ends fading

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
    vec3 random_vec = 2.0 * textureLod(u_random_map, 4.0 * v_uv, 0.0).rgb - 1.0;

    // Per-pixel constants, hoisted out of the sample loop (llvmpipe does not).
    // tex_scale carries the sign of w = -q.z; view_z's 2 d - 1 + A folds to
    // 2 d + depth_bias; the fade's division becomes a multiply-add.
    vec2 tex_scale = -0.5 * vec2(u_proj[0][0], u_proj[1][1]);
    float depth_bias = u_proj[2][2] - 1.0;
    float fade_scale = 1.0 / (u_fade_end - u_fade_start);
    float fade_bias = u_fade_end * fade_scale;
    float occlusion = 0.0;
    for (int i = 0; i < SAMPLE_COUNT; ++i) {
        vec3 offset = reflect(offsets[i], random_vec);
        // Flip into n's hemisphere: a compare and a select, cheaper than sign()
        // (which differs only for an offset exactly in the tangent plane).
        float flipped_radius = dot(offset, n) < 0.0 ? -u_radius : u_radius;
        vec3 q = p + flipped_radius * offset;
        // q's projective texture coordinates (texture matrix x projection x q,
        // divided by w = -q.z), written out for a symmetric perspective; one
        // reciprocal of q.z serves them and r.
        float inv_qz = 1.0 / q.z;
        vec2 q_uv = q.xy * (tex_scale * inv_qz) + 0.5;
        float rz = -u_proj[3][2] / (2.0 * depth_at(u_depth_map, q_uv) + depth_bias);  // view_z
        vec3 r = (rz * inv_qz) * q;
        // Luna's p.z - r.z in a view space looking down +z: how far r is in
        // front of p. Here z is negative in front, so it is r.z - p.z.
        float dist_z = r.z - p.z;
        vec3 d = r - p;
        float dp = max(dot(n, d), 0.0) * inversesqrt(max(dot(d, d), 1e-12));  // n . normalize(r - p)
        // Occlusion falls off with the depth gap, linearly from fade start to
        // fade end; below epsilon the sample is taken to lie on p's own
        // surface and does not occlude.
        float fade = dist_z <= u_epsilon ? 0.0 : clamp(fade_bias - dist_z * fade_scale, 0.0, 1.0);
        occlusion += dp * fade;
    }
    float access = 1.0 - occlusion / float(SAMPLE_COUNT);
    // Far away the depth buffer is too coarse for the test: fade AO out.
    access = mix(access, 1.0, smoothstep(u_far_fade.x, u_far_fade.y, -pz));
    o_access = pack_access(clamp(pow(access, u_power), 0.0, 1.0));
    o_guide = pack_guide(n, -pz);
}
