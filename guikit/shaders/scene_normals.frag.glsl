#version 330 core
in vec3 v_normal;
flat in float v_material;  // the deferred lighting's material index
out vec4 o_normal;

void main() {
    // Interpolation shortens normals; the AO passes want unit ones.
    o_normal = vec4(normalize(v_normal), v_material);
}
