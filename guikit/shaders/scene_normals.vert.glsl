#version 330 core
// Normal/depth pass: view-space normals out, the scene depth into the depth
// buffer. gl_Position is computed exactly as in scene_lit.vert.glsl and
// declared invariant, so the lighting pass's depth test EQUAL matches.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 6) in float a_material;
uniform mat4 u_view;
uniform mat4 u_view_proj;
out vec3 v_normal;
flat out float v_material;
invariant gl_Position;

void main() {
    // The view matrix is a rotation plus translation, so its 3x3 part maps normals.
    v_normal = mat3(u_view) * a_normal;
    v_material = a_material;
    gl_Position = u_view_proj * vec4(a_position, 1.0);
}
