#version 330 core
// The AO chain's sky mask, drawn before the AO pass (every AO mode): the AO
// and blur passes then run with a depth test against it, so llvmpipe skips
// the sky's 4x4 blocks instead of running their whole shader (it does not
// skip a branch not taken: the sample loop cost as much on sky as on geometry,
// and the sky is half of the starting view).
//
// Depth: 1 where the AO pass's depth texel (the same snapped texel, see
// texel_centre) is sky, 0 where it is geometry; the later passes draw at 0.5
// with GL_GREATER. Colour: every map of the chain gets what the skipped passes
// would have written over sky -- access 1 with no edge bits (a sky texel pairs
// with no geometry texel, and blurring sky gives 1), the sky guide, and access
// 1 in the map the lighting samples. Geometry texels are overwritten later.
#include "ao_common.glsl"

in vec2 v_uv;
uniform sampler2D u_depth_map;   // full size, depth buffer, nearest

layout(location = 0) out vec4 o_ao;       // the AO pass's map
layout(location = 1) out vec4 o_guide;
layout(location = 2) out vec4 o_edged;    // the edge test's map (ping-pong partner)
layout(location = 3) out vec4 o_access;   // the plain access the lighting samples

void main() {
    vec2 uv = texel_centre(v_uv, vec2(textureSize(u_depth_map, 0)));
    float depth = textureLod(u_depth_map, uv, 0.0).r;
    gl_FragDepth = depth >= 1.0 ? 1.0 : 0.0;
    vec4 sky = vec4(pack_access(1.0).xy, 0.0, 0.0);
    o_ao = sky;
    o_edged = sky;
    // The normal map is cleared to (0, 0, 1) where there is sky.
    o_guide = pack_guide(vec3(0.0, 0.0, 1.0), SKY_DEPTH);
    o_access = vec4(1.0);
}
