#version 330 core
// guikit's UI quads: one instance per quad, corners from gl_VertexID (a 4-vertex strip).
// Positions are framebuffer pixels with y down; texture coordinates are atlas pixels.
// Every quad may be a 9-slice: the per-quad constants of the mapping are worked out
// here, once per vertex, so the fragment shader does a few min/max per axis (cheap on
// software rasterisers too). Margins of zero give a plain stretch.
layout(location = 0) in vec4 a_rect;     // x, y, width, height
layout(location = 1) in vec4 a_uv;       // u0, v0, u1, v1 in atlas pixels
layout(location = 2) in vec4 a_margins;  // 9-slice left, top, right, bottom (source pixels)
layout(location = 3) in vec4 a_color;    // premultiplied RGBA
layout(location = 4) in float a_page;    // unused here: a batch binds one page

uniform vec2 u_viewport;

out vec2 v_local;           // pixels from the quad's top-left corner
flat out vec2 v_source;     // source top-left, atlas pixels
flat out vec2 v_edge0;      // destination size of the left / top margin
flat out vec2 v_edge1;      // where the right / bottom margin starts
flat out vec2 v_mid;        // destination size of the stretched middle
flat out vec2 v_margin_scale;  // source pixels per destination pixel in the margins
flat out vec2 v_mid_scale;  // source pixels per destination pixel in the middle
flat out vec2 v_source_mid;  // source pixels of the middle (skipped whole past v_edge1)
out vec4 v_color;

void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    vec2 size = a_rect.zw;
    vec2 lead = a_margins.xy;
    vec2 trail = a_margins.zw;
    // Margins shrink together when the quad is smaller than they are.
    vec2 k = min(vec2(1.0), size / max(lead + trail, vec2(1e-4)));
    vec2 d0 = lead * k;
    vec2 d1 = trail * k;
    vec2 mid = max(size - d0 - d1, vec2(0.0));
    vec2 source_mid = (a_uv.zw - a_uv.xy) - lead - trail;
    v_local = corner * size;
    v_source = a_uv.xy;
    v_edge0 = d0;
    v_edge1 = size - d1;
    v_mid = mid;
    v_margin_scale = 1.0 / k;
    v_mid_scale = source_mid / max(mid, vec2(1e-4));
    v_source_mid = source_mid;
    v_color = a_color;
    vec2 position = a_rect.xy + v_local;
    gl_Position = vec4(position.x / u_viewport.x * 2.0 - 1.0,
                       1.0 - position.y / u_viewport.y * 2.0, 0.0, 1.0);
}
