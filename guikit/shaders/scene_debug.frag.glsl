#version 330 core
// Debug views of the SSAO inputs and output, drawn over the frame.
#include "ao_common.glsl"
in vec2 v_uv;
uniform int u_view;               // 0: ambient map, 1: normals, 2: depth
uniform sampler2D u_ao_map;
uniform sampler2D u_normal_map;
uniform sampler2D u_depth_map;
uniform mat4 u_proj;
uniform float u_depth_range;      // view depth shown as white
out vec4 o_colour;

void main() {
    if (u_view == 0) {
        o_colour = vec4(vec3(texture(u_ao_map, v_uv).r), 1.0);
    } else if (u_view == 1) {
        o_colour = vec4(0.5 * texture(u_normal_map, v_uv).xyz + 0.5, 1.0);
    } else {
        float d = texture(u_depth_map, v_uv).r;
        float shade = d >= 1.0 ? 1.0 : clamp(-view_z(d, u_proj) / u_depth_range, 0.0, 1.0);
        o_colour = vec4(vec3(shade), 1.0);
    }
}
