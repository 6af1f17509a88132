#version 330 core
// The lighting pass, deferred: each geometry pixel shaded once from what the
// normal pass already wrote (view-space normal, material index in alpha, and
// the depth), instead of rasterising the scene a second time with depth test
// EQUAL and interpolating 20 varyings. The same Blinn-Phong with Schlick
// Fresnel, PCF shadow of the first light and ambient access as
// scene_lit.frag.glsl, in view space: the eye sits at the origin and the
// lights' directions come rotated into view space.
//
// OUTPUT (0: lit colour, 1: access as grey, 2: constant 1/8), HAS_ACCESS (0:
// mode "off", no AO tap), LIGHT_COUNT and the material tables (MATERIAL_COUNT, MATERIAL_ALBEDO, MATERIAL_SURFACE: F0
// and roughness per material) are #defines.

uniform sampler2D u_normal_map;      // view normal xyz, material index in w
uniform sampler2D u_depth_map;       // the normal pass's depth
uniform sampler2D u_ao_map;          // .r is the access (AO map size, linear)
uniform sampler2DShadow u_shadow_map;
uniform vec2 u_inv_size;             // 1 / render size
uniform vec2 u_unproject;            // 1 / P[0][0], 1 / P[1][1]
uniform vec2 u_depth_to_z;           // A = P[2][2], B = P[2][3]: view z = -B / (z_ndc + A)
uniform mat4 u_view_to_shadow;       // view space -> shadow-map texture coordinates and depth
uniform vec3 u_ambient;
uniform vec3 u_light_dir[3];         // in view space
uniform vec3 u_light_strength[3];

out vec4 o_colour;

const vec3 ALBEDO[MATERIAL_COUNT] = MATERIAL_ALBEDO;
const vec2 SURFACE[MATERIAL_COUNT] = MATERIAL_SURFACE;

vec3 blinn_phong(vec3 strength, vec3 to_light, vec3 n, vec3 to_eye, vec3 albedo, vec2 surface) {
    float n_dot_l = max(dot(n, to_light), 0.0);
    vec3 h = to_light + to_eye;
    h *= inversesqrt(dot(h, h));
    float shininess = max((1.0 - surface.y) * 256.0, 1.0);
    float f = 1.0 - max(dot(h, to_light), 0.0);
    float fresnel = surface.x + (1.0 - surface.x) * (f * f) * (f * f) * f;  // Schlick
    float x = max(dot(n, h), 0.0);
    float lobe = x / (shininess - shininess * x + x);  // Schlick's stand-in for pow(x, m)
    float specular = fresnel * (shininess + 8.0) / 8.0 * lobe;
    specular = specular / (specular + 1.0);
    return strength * n_dot_l * (albedo + vec3(specular));
}

void main() {
    vec2 uv = gl_FragCoord.xy * u_inv_size;
#if HAS_ACCESS
    float access = clamp(texture(u_ao_map, uv).r, 0.0, 1.0);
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
    float z = -u_depth_to_z.y / (2.0 * depth - 1.0 + u_depth_to_z.x);
    vec3 p = vec3((2.0 * uv - 1.0) * u_unproject * -z, z);
    vec3 n = g.xyz * inversesqrt(dot(g.xyz, g.xyz));
    vec3 to_eye = -p * inversesqrt(dot(p, p));
    int material = int(g.w + 0.5);
    vec3 albedo = ALBEDO[material];
    vec2 surface = SURFACE[material];
    vec3 colour = access * u_ambient * albedo;
    float shadow = texture(u_shadow_map, (u_view_to_shadow * vec4(p, 1.0)).xyz);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 contribution = blinn_phong(u_light_strength[i], -u_light_dir[i], n, to_eye,
                                        albedo, surface);
        colour += (i == 0 ? shadow : 1.0) * contribution;
    }
    o_colour = vec4(colour, 1.0);
#endif
}
