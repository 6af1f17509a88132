#version 330 core
// Ground-truth-based AO (Jimenez et al. 2016, after XeGTAO): for a few screen
// directions ("slices") find the highest horizon on each side within the
// radius, then integrate the cosine-weighted visible arc between the two
// horizons analytically. The slice angle and step offsets are jittered per
// pixel; the bilateral blur removes the pattern.
#include "ao_common.glsl"

in vec2 v_uv;

uniform sampler2D u_normal_map;
uniform sampler2D u_depth_map;
uniform mat4 u_proj;
uniform mat4 u_inv_proj;
uniform vec2 u_ao_size;       // AO map size in pixels
uniform float u_proj_scale;   // AO-map pixels per view unit at view depth 1
// SLICES, STEPS and STEP_POWER are #defines, so that the loops unroll (and
// an even spacing costs no pow).
uniform float u_radius;
uniform float u_falloff;      // fraction of the radius over which samples fade out
uniform float u_power;
uniform vec2 u_far_fade;

layout(location = 0) out vec4 o_access;
layout(location = 1) out vec4 o_guide;

const float PI = 3.14159265;
const float HALF_PI = 1.57079633;

float gradient_noise(vec2 pixel) {
    return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

vec3 view_position(vec2 uv, float depth) {
    // The eye ray through uv, scaled to reach view z = -1.
    vec3 ray = vec3((2.0 * uv - 1.0) * vec2(1.0 / u_proj[0][0], 1.0 / u_proj[1][1]), -1.0);
    return view_z(depth, u_proj) * -ray;
}

// The surface normal of the depth buffer itself (XeGTAO does the same): the
// horizons come from depth samples, and measured against the interpolated
// vertex normal the flat facets of a curved mesh would occlude themselves.
// Each axis takes the neighbour whose depth is closer, so edges stay sharp.
vec3 depth_normal(vec2 uv, vec3 p, vec2 texel) {
    vec3 left = view_position(uv - vec2(texel.x, 0.0), depth_at(u_depth_map, uv - vec2(texel.x, 0.0)));
    vec3 right = view_position(uv + vec2(texel.x, 0.0), depth_at(u_depth_map, uv + vec2(texel.x, 0.0)));
    vec3 down = view_position(uv - vec2(0.0, texel.y), depth_at(u_depth_map, uv - vec2(0.0, texel.y)));
    vec3 up = view_position(uv + vec2(0.0, texel.y), depth_at(u_depth_map, uv + vec2(0.0, texel.y)));
    vec3 dx = abs(right.z - p.z) < abs(p.z - left.z) ? right - p : p - left;
    vec3 dy = abs(up.z - p.z) < abs(p.z - down.z) ? up - p : p - down;
    return normalize(cross(dx, dy));
}

// The rise (see main) of the solid behind a depth sample, seen from p: the
// thickness heuristic. The visible surface at the sample (f = q - p) is taken
// to go on for THICKNESS along the eye ray; that segment, clipped to the
// radius sphere about p, is what can occlude p. Elevation along a straight
// segment changes monotonically, so its highest point is one of the two
// clipped ends. (The plain horizon search sees only q itself, and misses the
// parts of a column that hide behind its silhouette and the undersides the
// camera cannot see.) Within the radius every eye ray is nearly parallel to
// p's, so `ray` is p's (away from the eye) and `ray_n` = ray . n: the ends
// then cost scalar arithmetic only.
float thick_rise(vec3 f, vec3 n, vec3 ray, float ray_n, float inv_pn_length, float radius) {
    float fn = dot(f, n);
    float ff = dot(f, f);
    float b = dot(f, ray);
    float disc = b * b - ff + radius * radius;
    float root = sqrt(max(disc, 0.0));
    float t0 = clamp(-b - root, 0.0, THICKNESS);
    float t1 = clamp(-b + root, 0.0, THICKNESS);
    float rise0 = (fn + t0 * ray_n) * inversesqrt(max(ff + t0 * (2.0 * b + t0), 1e-12));
    float rise1 = (fn + t1 * ray_n) * inversesqrt(max(ff + t1 * (2.0 * b + t1), 1e-12));
    return disc > 0.0 && t0 < t1 ? clamp(max(rise0, rise1) * inv_pn_length, 0.0, 1.0) : 0.0;
}

float integrate_arc(float h, float n_angle, float cos_n) {
    return 0.25 * (cos_n + 2.0 * h * sin(n_angle) - cos(2.0 * h - n_angle));
}

void main() {
    vec2 uv;
    vec3 n, p;
    if (!ao_pixel(u_normal_map, u_depth_map, v_uv, u_proj, u_inv_proj, uv, n, p)) {
        o_access = pack_access(1.0);
        o_guide = pack_guide(n, SKY_DEPTH);
        return;
    }
    float pz = p.z;
    vec3 view_dir = normalize(-p);
    vec3 shading_normal = n;
    n = depth_normal(uv, p, 1.0 / vec2(textureSize(u_depth_map, 0)));
    float radius_px = u_radius * u_proj_scale / -pz;
    float falloff_mul = -1.0 / (u_falloff * u_radius);
    float falloff_add = (1.0 - u_falloff) / u_falloff + 1.0;
    float slice_noise = gradient_noise(gl_FragCoord.xy);
    float step_noise = fract(slice_noise * 7.31 + 0.37);
    vec2 depth_size = vec2(textureSize(u_depth_map, 0));
    float ray_n = -dot(view_dir, n);

    float visibility = 0.0;
    for (int s = 0; s < SLICES; ++s) {
        float phi = (float(s) + slice_noise) * PI / float(SLICES);
        vec2 omega = vec2(cos(phi), sin(phi));
        vec3 direction = vec3(omega, 0.0);
        vec3 ortho = direction - dot(direction, view_dir) * view_dir;
        vec3 axis = normalize(cross(ortho, view_dir));
        vec3 pn = n - axis * dot(n, axis);
        float pn_length = length(pn);
        float cos_n = clamp(dot(pn, view_dir) / pn_length, -1.0, 1.0);
        float n_angle = sign(dot(ortho, pn)) * acos(cos_n);
        // Horizons are tracked as elevations above the tangent plane rather
        // than as angles from the view vector: depth samples snap to texel
        // centres, a little off the slice, and on a plane an off-slice point
        // would read as a raised horizon. Elevation above the plane is 0 for
        // every point of the plane; dividing its sine by |pn| turns it into
        // the elevation within the slice for points that do lie in it.
        float rise_plus = 0.0;
        float rise_minus = 0.0;
        float inv_pn_length = 1.0 / pn_length;
        for (int j = 0; j < STEPS; ++j) {
            // Evenly spaced by default (STEP_POWER 1), not XeGTAO's t^2: the
            // horizons that matter most here (the floor seen from a column's
            // foot, the column seen from the floor) lie near the radius, where
            // t^2 put one step in six, and the maximum of too few samples
            // under-estimates the horizon.
            float t = (float(j) + step_noise) / float(STEPS);
            if (STEP_POWER != 1.0) {
                t = pow(t, STEP_POWER);
            }
            vec2 offset = omega * (t * radius_px + 1.0) / u_ao_size;
            for (int side = 0; side < 2; ++side) {
                vec2 at = texel_centre(side == 0 ? uv + offset : uv - offset, depth_size);
                float d = depth_at(u_depth_map, at);
#if USE_THICKNESS
                float rise = d >= 1.0 ? 0.0 : thick_rise(view_position(at, d) - p, n, -view_dir,
                                                         ray_n, inv_pn_length, u_radius);
#else
                vec3 delta = view_position(at, d) - p;
                float dist = length(delta);
                float weight = d >= 1.0 ? 0.0 : clamp(dist * falloff_mul + falloff_add, 0.0, 1.0);
                float rise = weight * clamp(dot(delta, n) / (dist * pn_length), 0.0, 1.0);
#endif
                if (side == 0) {
                    rise_plus = max(rise_plus, rise);
                } else {
                    rise_minus = max(rise_minus, rise);
                }
            }
        }
        float h_plus = n_angle + HALF_PI - asin(rise_plus);
        float h_minus = n_angle - HALF_PI + asin(rise_minus);
        visibility += pn_length * (integrate_arc(h_plus, n_angle, cos_n)
                                   + integrate_arc(h_minus, n_angle, cos_n));
    }
    // Not clamped: with few slices an open surface scatters about 1 both ways,
    // and the blur averages that to 1 only if the values above 1 survive.
    float access = max(visibility / float(SLICES), 0.0);
    access = mix(access, 1.0, smoothstep(u_far_fade.x, u_far_fade.y, -pz));
    o_access = pack_access(pow(access, u_power));
    o_guide = pack_guide(shading_normal, -pz);
}
