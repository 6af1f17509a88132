#version 330 core
// Lighting pass, drawn with depth test EQUAL over the normal pass's depth.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_albedo;
layout(location = 3) in float a_fresnel;
layout(location = 4) in float a_roughness;
layout(location = 5) in float a_access;
layout(location = 7) in vec2 a_uv;  // mode "aomap": the AO atlas's coordinates
uniform mat4 u_view_proj;
uniform mat4 u_view_proj_tex;     // world -> AO-map texture coordinates (projective)
uniform mat4 u_shadow_transform;  // world -> shadow-map texture coordinates and depth
out vec3 v_world;
out vec3 v_normal;
out vec3 v_albedo;
out vec2 v_material;
out float v_access;
out vec2 v_uv;
out vec4 v_ao_coord;
out vec4 v_shadow_coord;
invariant gl_Position;

void main() {
    vec4 world = vec4(a_position, 1.0);
    v_world = a_position;
    v_normal = a_normal;
    v_albedo = a_albedo;
    v_material = vec2(a_fresnel, a_roughness);
    v_access = a_access;
    v_uv = a_uv;
    v_ao_coord = u_view_proj_tex * world;
    v_shadow_coord = u_shadow_transform * world;
    gl_Position = u_view_proj * vec4(a_position, 1.0);
}
