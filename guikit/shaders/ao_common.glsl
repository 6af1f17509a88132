// Helpers shared by the AO passes (ssao, crytek, gtao) and the bilateral blur.
//
// Each AO pass writes two RGBA8 targets at AO-map size: the access and a guide
// texel (view-space normal, view depth) from which blur_mask.frag.glsl works
// out, once per frame, which neighbours each blur tap may use. RGBA8 because
// it is llvmpipe's fast path: it fetches three to four times faster than any
// 16-bit or float format, so values that need more than 8 bits are split over
// two channels (pack16 / unpack16).

// The access is stored halved, so that gtao's raw values, which scatter a
// little above 1 on open ground, survive until the blur averages them.
const float ACCESS_RANGE = 2.0;
// View depths up to this are kept in the guide (to 1/256 of a unit); beyond
// it the AO has long faded out.
const float GUIDE_DEPTH_RANGE = 255.0;

vec2 pack16(float v) {
    float s = floor(clamp(v, 0.0, 1.0) * 65535.0 + 0.5);
    float high = floor(s / 256.0);
    return vec2(high, s - 256.0 * high) / 255.0;
}

// An RGBA8 texel reads back as exactly k / 255, so no rounding is needed: one
// dot product (this runs for every blur tap).
float unpack16(vec2 p) {
    return dot(p, vec2(255.0 * 256.0, 255.0) / 65535.0);
}

vec4 pack_access(float access) {
    return vec4(pack16(access / ACCESS_RANGE), 0.0, 1.0);
}

float unpack_access(vec4 texel) {
    return ACCESS_RANGE * unpack16(texel.xy);
}

// The guide: the normal's x and y in R and G (8 bits each), and in B and A
// the view depth to 15 bits (B the high 8, A the low 7) with the sign of the
// normal's z as A's top bit. The edge mask decodes twenty-two of these per
// pixel, so the layout is chosen for a cheap decode: a square root for the
// normal's z, and for the depth one comparison (the sign bit) and a dot
// product -- no floor, since an RGBA8 texel reads back as exactly k / 255.
vec4 pack_guide(vec3 n, float depth) {
    float q = floor(clamp(depth / GUIDE_DEPTH_RANGE, 0.0, 1.0) * 32767.0 + 0.5);
    float high = floor(q / 128.0);
    float low = q - 128.0 * high + (n.z < 0.0 ? 128.0 : 0.0);
    return vec4(0.5 * n.xy + 0.5, vec2(high, low) / 255.0);
}

// (unit normal, view depth) of a guide texel.
vec4 unpack_guide(vec4 texel) {
    const float DEPTH_STEP = GUIDE_DEPTH_RANGE / 32767.0;
    vec2 e = 2.0 * texel.xy - 1.0;
    bool z_negative = texel.w > 0.5;  // A >= 128 / 255: the sign bit is set
    float depth = dot(texel.zw, vec2(255.0 * 128.0, 255.0) * DEPTH_STEP)
                  - (z_negative ? 128.0 * DEPTH_STEP : 0.0);
    float z = sqrt(max(0.0, 1.0 - dot(e, e)));
    return vec4(e, z_negative ? -z : z, depth);
}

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
    // textureLod: llvmpipe works out derivatives for plain texture() calls; and
    // the fetch is made unconditionally, then replaced: a fetch under a
    // condition cost llvmpipe a third of the SSAO pass.
    float depth = textureLod(depth_map, uv, 0.0).r;
    return any(greaterThan(abs(uv - 0.5), vec2(0.5))) ? 1.0 : depth;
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

// What every AO pass starts from: the AO pixel's texel-centred uv, its
// view-space normal n, and its view-space position p = (p_z / v_z) v rebuilt
// from the depth buffer and the inverse projection. False for a sky texel.
bool ao_pixel(sampler2D normal_map, sampler2D depth_map, vec2 v_uv, mat4 proj,
              mat4 inv_proj, out vec2 uv, out vec3 n, out vec3 p) {
    uv = texel_centre(v_uv, vec2(textureSize(depth_map, 0)));
    n = normalize(textureLod(normal_map, uv, 0.0).xyz);
    float depth = textureLod(depth_map, uv, 0.0).r;
    vec3 v = near_point(uv, inv_proj);
    p = (view_z(depth, proj) / v.z) * v;
    return depth < 1.0;
}
