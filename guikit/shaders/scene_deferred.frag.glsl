#version 330 core
// The lighting pass, deferred: each geometry pixel shaded once from what the
// normal pass already wrote (view-space normal, material index in alpha, and
// the depth), instead of rasterising the scene a second time with depth test
// EQUAL and interpolating 20 varyings. The same Blinn-Phong with Schlick
// Fresnel, PCF shadow of the first light and ambient access as
// scene_lit.frag.glsl, in view space: the eye sits at the origin and the
// lights' directions come rotated into view space.
//
// No uniforms but the samplers: what changes per frame arrives as flat or
// noperspective inputs from scene_deferred.vert.glsl (llvmpipe reloads a
// fragment-shader uniform lane by lane for every 8 pixels), and what is fixed
// for a scene is compiled in. #defines: OUTPUT (0: lit colour, 1: access as
// grey, 2: constant 1/8), HAS_ACCESS (0: mode "off", no AO tap), LIGHT_COUNT,
// LIGHT_STRENGTH (vec3[LIGHT_COUNT]), and MATERIAL_PICK, statements that set
// `albedo`, `ambient` (the scene's ambient light times the albedo) and
// `surface` (Fresnel F0, shininess m, (m + 8) / 8) from the material index
// `material` by comparisons and selects: a constant array indexed per pixel
// is a lane-by-lane load on llvmpipe, a select is one instruction.

uniform sampler2D u_normal_map;      // view normal xyz, material index in w
uniform sampler2D u_depth_map;       // the normal pass's depth
uniform sampler2D u_ao_map;          // .r is the access (AO map size, linear)
uniform sampler2DShadow u_shadow_map;

noperspective in vec3 v_ray;         // view-space position / view distance
noperspective in vec3 v_shadow_ray;  // its shadow-map coordinates (linear part)
noperspective in vec2 v_uv;          // the AO map's coordinate
flat in vec3 v_shadow_origin;
flat in vec2 v_depth_to_distance;    // distance = x / (depth + y)
flat in vec3 v_to_light[LIGHT_COUNT];

out vec4 o_colour;

const vec3 STRENGTH[LIGHT_COUNT] = LIGHT_STRENGTH;

// Blinn-Phong with Schlick's Fresnel, as scene_lit.frag.glsl: the specular
// lobe is Schlick's rational stand-in for pow(x, m), x / (m - m x + x), scaled
// by F (m + 8) / 8 and kept below 1 by s / (s + 1); the two divisions are
// folded into one, s / (s + 1) = F k x / (F k x + m - m x + x).
vec3 blinn_phong(vec3 strength, vec3 to_light, vec3 n, vec3 to_eye, vec3 albedo, vec3 surface) {
    float n_dot_l = max(dot(n, to_light), 0.0);
    vec3 h = to_light + to_eye;
    h *= inversesqrt(dot(h, h));
    float f = 1.0 - max(dot(h, to_light), 0.0);
    float f2 = f * f;
    float fresnel = surface.x + (1.0 - surface.x) * (f2 * f2 * f);
    float x = max(dot(n, h), 0.0);
    float m = surface.y;
    float lobe = fresnel * surface.z * x;
    float specular = lobe / (lobe + m - m * x + x);
    return strength * n_dot_l * (albedo + vec3(specular));
}

void main() {
#if HAS_ACCESS
    float access = texture(u_ao_map, v_uv).r;  // RGBA8: already in [0, 1]
#else
    float access = 1.0;  // mode "off": no tap
#endif
#if OUTPUT == 1
    o_colour = vec4(vec3(access), 1.0);
#elif OUTPUT == 2
    o_colour = vec4(0.125);
#else
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 g = texelFetch(u_normal_map, pixel, 0);
    float depth = texelFetch(u_depth_map, pixel, 0).r;
    float distance = v_depth_to_distance.x / (depth + v_depth_to_distance.y);
    vec3 n = g.xyz * inversesqrt(dot(g.xyz, g.xyz));
    vec3 to_eye = -v_ray * inversesqrt(dot(v_ray, v_ray));  // p = distance v_ray
    float material = g.w;
    vec3 albedo, ambient, surface;
    MATERIAL_PICK
    vec3 colour = access * ambient;
    float shadow = texture(u_shadow_map, distance * v_shadow_ray + v_shadow_origin);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 contribution = blinn_phong(STRENGTH[i], v_to_light[i], n, to_eye, albedo, surface);
        colour += (i == 0 ? shadow : 1.0) * contribution;
    }
    o_colour = vec4(colour, 1.0);
#endif
}
