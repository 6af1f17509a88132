// Helpers shared by the AO passes (ssao, crytek, gtao) and the bilateral blur.
//
// Each AO pass writes two targets at AO-map size: the access (R16) and a
// guide texel (view-space normal xyz, positive view depth; RGBA16F) from
// which blur_mask.frag.glsl works out, once per frame, which neighbours each
// blur tap may use.

// View-space z (negative in front of the camera) from a [0, 1] depth-buffer
// value: clip z = A z + B and clip w = -z, so z = -B / (z_ndc + A).
float view_z(float depth, mat4 proj) {
    float z_ndc = 2.0 * depth - 1.0;
    return -proj[3][2] / (z_ndc + proj[2][2]);
}

// Sky texels carry this depth so that the blur never mixes them with geometry.
const float SKY_DEPTH = 60000.0;

// The depth map is sampled with clamp-to-edge (llvmpipe's border colour path
// is much slower); a sample off the screen reads as the far plane instead,
// which is what Luna's white border gives.
float depth_at(sampler2D depth_map, vec2 uv) {
    bool outside = any(greaterThan(abs(uv - 0.5), vec2(0.5)));
    return outside ? 1.0 : texture(depth_map, uv).r;
}

// The AO map is smaller than the depth map, so an AO pixel's centre falls
// between depth texels; nearest sampling then picks a texel half a pixel off,
// and on a receding floor that moves p off its plane (self-occlusion bands).
// Snap to a depth texel's centre and rebuild p for exactly that texel.
vec2 texel_centre(vec2 uv, vec2 size) {
    return (floor(uv * size - 0.5) + 0.5) / size;
}

// The point v where the eye ray through uv meets the near plane (Luna's PosV).
vec3 near_point(vec2 uv, mat4 inv_proj) {
    vec4 h = inv_proj * vec4(2.0 * uv - 1.0, -1.0, 1.0);
    return h.xyz / h.w;
}
