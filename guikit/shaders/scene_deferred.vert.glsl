#version 330 core
// Deferred lighting: one triangle over the viewport at the far plane (depth
// 1). Drawn with depth test GREATER over the normal pass's depth it passes
// only where geometry is (stored depth below 1), and llvmpipe drops every
// block of sky before the fragment shader runs.
//
// Everything per frame reaches the fragment shader through this shader's
// outputs, not as fragment-shader uniforms: llvmpipe reloads a uniform in the
// fragment shader lane by lane, with a bounds check, for every 8 pixels (about
// a third of a millisecond per float per 1280x720 pass), while a flat input is
// one broadcast and a noperspective one a multiply-add. What varies over the
// screen is affine in the pixel position, so it is interpolated exactly:
//
//   v_ray          the eye ray through the pixel, scaled to view z = -1: the
//                  view-space position is p = d v_ray for a view distance d;
//   v_shadow_ray   the shadow-map coordinates of v_ray (the view-to-shadow
//                  matrix's linear part times v_ray), so that the shadow-map
//                  coordinate is d v_shadow_ray + v_shadow_origin;
//   v_uv           the pixel's texture coordinate (the AO map).
uniform vec2 u_unproject;        // 1 / P[0][0], 1 / P[1][1]
uniform vec2 u_depth_to_z;       // A = P[2][2], B = P[2][3]
uniform mat4 u_view_to_shadow;   // view space -> shadow-map coordinates and depth
uniform vec3 u_light_dir[3];     // the lights' directions, in view space (LIGHT_COUNT used)

noperspective out vec3 v_ray;
noperspective out vec3 v_shadow_ray;
noperspective out vec2 v_uv;
flat out vec3 v_shadow_origin;
flat out vec2 v_depth_to_distance;
flat out vec3 v_to_light[LIGHT_COUNT];

void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vec2 ndc = corner * 2.0 - 1.0;
    gl_Position = vec4(ndc, 1.0, 1.0);
    v_uv = corner;
    v_ray = vec3(ndc * u_unproject, -1.0);
    v_shadow_ray = mat3(u_view_to_shadow) * v_ray;
    v_shadow_origin = u_view_to_shadow[3].xyz;
    // View distance d = -z = B / (z_ndc + A) with z_ndc = 2 depth - 1, which is
    // (B / 2) / (depth + (A - 1) / 2): one division in the fragment shader.
    v_depth_to_distance = vec2(0.5 * u_depth_to_z.y, 0.5 * (u_depth_to_z.x - 1.0));
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        v_to_light[i] = -u_light_dir[i];
    }
}
