#version 330 core
// Full-screen triangle at the far plane (depth 1): drawn with depth test
// LEQUAL it covers exactly the pixels the scene left at the cleared depth.
uniform mat4 u_inv_view_proj;
out vec3 v_direction;

void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vec2 ndc = corner * 2.0 - 1.0;
    gl_Position = vec4(ndc, 1.0, 1.0);
    vec4 far_point = u_inv_view_proj * vec4(ndc, 1.0, 1.0);
    vec4 near_point = u_inv_view_proj * vec4(ndc, -1.0, 1.0);
    v_direction = far_point.xyz / far_point.w - near_point.xyz / near_point.w;
}
