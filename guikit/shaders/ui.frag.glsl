#version 330 core
// One premultiplied RGBA atlas: skins, images, glyphs (coverage as white) and a white
// block for solid fills. Blending is ONE, ONE_MINUS_SRC_ALPHA.
in vec2 v_local;
flat in vec2 v_source;
flat in vec2 v_edge0;
flat in vec2 v_edge1;
flat in vec2 v_mid;
flat in vec2 v_margin_scale;
flat in vec2 v_mid_scale;
flat in vec2 v_source_mid;
in vec4 v_color;

uniform sampler2D u_atlas;
uniform vec2 u_atlas_scale;  // 1 / atlas size

out vec4 frag_color;

void main() {
    vec2 p = v_local;
    vec2 texel = v_source
        + min(p, v_edge0) * v_margin_scale
        // Past the middle the whole source middle lies behind, even when a quad too small
        // for its margins squeezed the middle to nothing (as nine_slice_parts does).
        + mix(clamp(p - v_edge0, vec2(0.0), v_mid) * v_mid_scale, v_source_mid,
              step(v_edge1, p))
        + max(p - v_edge1, vec2(0.0)) * v_margin_scale;
    frag_color = texture(u_atlas, texel * u_atlas_scale) * v_color;
}
