#version 330 core
// The rectangles of a cached UI layer's cover, one quad each, in one draw: six vertices a
// rectangle, its corners from gl_VertexID, the rectangles from u_rects (x0, y0, x1, y1 in
// pixels, GL's bottom-left origin). Whole-pixel corners make each quad cover exactly the
// pixels a scissor of that rectangle lets through, and two triangles sharing an edge never
// both draw a pixel (a blended pixel is drawn once). v_uv runs 0..1 over the viewport.
uniform vec4 u_rects[16];
uniform vec2 u_viewport;
out vec2 v_uv;

const vec2 CORNERS[6] = vec2[](vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(1.0, 1.0),
                               vec2(0.0, 0.0), vec2(1.0, 1.0), vec2(0.0, 1.0));

void main() {
    vec4 rect = u_rects[gl_VertexID / 6];
    vec2 position = mix(rect.xy, rect.zw, CORNERS[gl_VertexID % 6]);
    v_uv = position / u_viewport;
    gl_Position = vec4(v_uv * 2.0 - 1.0, 0.0, 1.0);
}
