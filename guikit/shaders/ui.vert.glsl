#version 330 core
// guikit's UI quads: one instance per quad, corners from gl_VertexID (a 4-vertex strip).
// Positions are framebuffer pixels with y down; texture coordinates are atlas pixels,
// divided by the atlas size here, so atlas pages can grow without touching vertex data.
layout(location = 0) in vec4 a_rect;   // x, y, width, height
layout(location = 1) in vec4 a_uv;     // u0, v0, u1, v1 in atlas pixels
layout(location = 2) in vec4 a_color;  // premultiplied RGBA
layout(location = 3) in float a_texture;  // kind + 2 * page; kind 0 = skin, 1 = glyph

uniform vec2 u_viewport;
uniform sampler2D u_skin;
uniform sampler2D u_glyphs;

out vec2 v_uv;
out vec4 v_color;
flat out int v_kind;

void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    vec2 position = a_rect.xy + corner * a_rect.zw;
    v_kind = int(a_texture + 0.5) & 1;
    vec2 atlas_size = vec2(v_kind == 1 ? textureSize(u_glyphs, 0) : textureSize(u_skin, 0));
    v_uv = mix(a_uv.xy, a_uv.zw, corner) / atlas_size;
    v_color = a_color;
    gl_Position = vec4(position.x / u_viewport.x * 2.0 - 1.0,
                       1.0 - position.y / u_viewport.y * 2.0, 0.0, 1.0);
}
