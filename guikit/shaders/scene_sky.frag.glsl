#version 330 core
in vec3 v_direction;
// OUTPUT is a #define, as in scene_lit (0: colour, 1: the sky's access, 2:
// 1/8), one program each: llvmpipe ran the uniform branches at every pixel.
out vec4 o_colour;

// up^0.625 = up^(1/2) up^(1/8): three square roots, which llvmpipe runs as
// single instructions, where pow (exp2 of log2) was a third of the sky's cost.
// (The curve was up^0.6; the colours differ by under 2/255.)
float gradient(float up) {
    float r = sqrt(max(up, 0.0));
    return r * sqrt(sqrt(r));
}

void main() {
#if OUTPUT == 1
    o_colour = vec4(1.0);
#elif OUTPUT == 2
    o_colour = vec4(0.125);
#else
    float up = v_direction.y * inversesqrt(dot(v_direction, v_direction));  // normalised
    vec3 horizon = vec3(0.78, 0.84, 0.9);
    vec3 zenith = vec3(0.3, 0.46, 0.74);
    vec3 ground = vec3(0.55, 0.57, 0.6);
    vec3 colour = up >= 0.0 ? mix(horizon, zenith, gradient(up)) : mix(horizon, ground, -up);
    o_colour = vec4(colour, 1.0);
#endif
}
