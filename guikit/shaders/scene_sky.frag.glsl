#version 330 core
in vec3 v_direction;
uniform int u_output;  // as scene_lit: 1 and 2 write the sky's access (1) / 1/8
out vec4 o_colour;

void main() {
    if (u_output == 1) { o_colour = vec4(1.0); return; }
    if (u_output == 2) { o_colour = vec4(0.125); return; }
    float up = normalize(v_direction).y;
    vec3 horizon = vec3(0.78, 0.84, 0.9);
    vec3 zenith = vec3(0.3, 0.46, 0.74);
    vec3 ground = vec3(0.55, 0.57, 0.6);
    vec3 colour = up >= 0.0 ? mix(horizon, zenith, pow(up, 0.6)) : mix(horizon, ground, -up);
    o_colour = vec4(colour, 1.0);
}
