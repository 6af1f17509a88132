#version 330 core
// Skins are premultiplied RGBA, tinted; glyphs are coverage times a premultiplied colour.
// Blending is ONE, ONE_MINUS_SRC_ALPHA.
in vec2 v_uv;
in vec4 v_color;
flat in int v_kind;

uniform sampler2D u_skin;
uniform sampler2D u_glyphs;

out vec4 frag_color;

void main() {
    if (v_kind == 1) {
        frag_color = v_color * texture(u_glyphs, v_uv).r;
    } else {
        frag_color = texture(u_skin, v_uv) * v_color;
    }
}
