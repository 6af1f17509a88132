// Helpers shared by the AO passes (ssao, crytek, gtao) and the bilateral blur.
//
// The AO passes write one RGBA16F texel per AO-map pixel: the view-space
// normal (octahedral, 2 channels), the view depth (positive, along -z) and the
// access. The blur then needs a single fetch per tap for its edge test.

vec2 oct_wrap(vec2 v) {
    return (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
}

vec2 encode_normal(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    return n.z >= 0.0 ? n.xy : oct_wrap(n.xy);
}

vec3 decode_normal(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    float t = clamp(-n.z, 0.0, 1.0);
    n.x += n.x >= 0.0 ? -t : t;
    n.y += n.y >= 0.0 ? -t : t;
    return normalize(n);
}

// View-space z (negative in front of the camera) from a [0, 1] depth-buffer
// value: clip z = A z + B and clip w = -z, so z = -B / (z_ndc + A).
float view_z(float depth, mat4 proj) {
    float z_ndc = 2.0 * depth - 1.0;
    return -proj[3][2] / (z_ndc + proj[2][2]);
}

// Sky texels carry this depth so that the blur never mixes them with geometry.
const float SKY_DEPTH = 60000.0;
