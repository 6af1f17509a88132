#version 330 core
// Blinn-Phong with Schlick Fresnel for three directional lights, PCF shadows
// from the first light, and an ambient term scaled by the ambient access only.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_albedo;
in vec2 v_material;
in float v_access;
in vec2 v_uv;
in vec4 v_ao_coord;
in vec4 v_shadow_coord;

uniform sampler2D u_ao_map;          // .r is the access
uniform sampler2D u_aomap;           // mode "aomap": the scene's baked AO atlas
uniform sampler2DShadow u_shadow_map;
// ACCESS_SOURCE (0: AO map, 1: baked per-vertex, 2: none, 3: baked atlas) and OUTPUT (0: lit
// colour, 1: access as grey, 2: constant 1/8) are #defines, one program each:
// llvmpipe runs both sides of a branch on a uniform, which cost the lit colour
// about a tenth.
uniform vec3 u_eye;
uniform vec3 u_ambient;
uniform vec3 u_light_dir[3];
uniform vec3 u_light_strength[3];
// LIGHT_COUNT is a #define (the lights with non-zero strength, which come
// first): a constant loop unrolls, and llvmpipe indexes uniform arrays with a
// variable index slowly.

out vec4 o_colour;

float shadow_factor() {
    // One hardware percentage-closer tap: the 2x2 nearest shadow texels are
    // each compared with the depth and the results filtered bilinearly.
    return textureProj(u_shadow_map, v_shadow_coord);
}

float ambient_access() {
#if ACCESS_SOURCE == 0
    return clamp(textureProj(u_ao_map, v_ao_coord.xyw).r, 0.0, 1.0);
#elif ACCESS_SOURCE == 1
    return v_access;
#elif ACCESS_SOURCE == 3
    return texture(u_aomap, v_uv).r;
#else
    return 1.0;
#endif
}

vec3 blinn_phong(vec3 strength, vec3 to_light, vec3 n, vec3 to_eye) {
    float n_dot_l = max(dot(n, to_light), 0.0);
    vec3 h = to_light + to_eye;
    h *= inversesqrt(dot(h, h));  // normalize, which llvmpipe runs as a division
    float shininess = max((1.0 - v_material.y) * 256.0, 1.0);
    float f = 1.0 - max(dot(h, to_light), 0.0);
    float fresnel = v_material.x + (1.0 - v_material.x) * (f * f) * (f * f) * f;  // Schlick
    // Schlick's rational stand-in for pow(x, m): x / (m - m x + x). llvmpipe's
    // pow (exp2 of log2) was a third of this pass.
    float x = max(dot(n, h), 0.0);
    float lobe = x / (shininess - shininess * x + x);
    float specular = fresnel * (shininess + 8.0) / 8.0 * lobe;
    // Luna's trick: keep the specular below 1 so LDR colours do not blow out.
    specular = specular / (specular + 1.0);
    return strength * n_dot_l * (v_albedo + vec3(specular));
}

void main() {
    float access = ambient_access();
#if OUTPUT == 1
    o_colour = vec4(vec3(access), 1.0);
#elif OUTPUT == 2
    o_colour = vec4(0.125);
#else
    vec3 n = v_normal * inversesqrt(dot(v_normal, v_normal));
    vec3 to_eye = u_eye - v_world;
    to_eye *= inversesqrt(dot(to_eye, to_eye));
    vec3 colour = access * u_ambient * v_albedo;
    float shadow = shadow_factor();
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 contribution = blinn_phong(u_light_strength[i], -u_light_dir[i], n, to_eye);
        colour += (i == 0 ? shadow : 1.0) * contribution;
    }
    o_colour = vec4(colour, 1.0);
#endif
}
