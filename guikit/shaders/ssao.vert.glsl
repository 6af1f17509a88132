#version 330 core
// Full-screen triangle for the AO passes. Besides the texture coordinate it
// gives each pixel v_ray, the view-space point on the near plane the pixel's
// eye ray passes through (Luna's PosV), interpolated linearly across the screen.
uniform mat4 u_inv_proj;
out vec2 v_uv;
out vec3 v_ray;

void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_uv = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
    vec4 near_point = u_inv_proj * vec4(corner * 2.0 - 1.0, -1.0, 1.0);
    v_ray = near_point.xyz / near_point.w;
}
