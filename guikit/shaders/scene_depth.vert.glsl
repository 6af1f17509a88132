#version 330 core
// Shadow-map pass: positions only, into the light's clip space.
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_view_proj;

void main() {
    gl_Position = u_light_view_proj * vec4(a_position, 1.0);
}
