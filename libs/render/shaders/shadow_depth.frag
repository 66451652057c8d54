#version 450 core
// The shadow pass's depth. Plain: the rasterised depth (a directional light's orthographic
// projection, already linear). Variant LINEAR_DEPTH (spot and point lights): the distance to the
// light over the map's far distance, so that the lookup's bias is in world units everywhere;
// variant POINT_DEPTH (impostors into such a map): shadow_depth.vert gives the point its centre's
// distance as its rasterised depth, and nothing here writes depth.

layout(location = 0) in vec3 v_World;
layout(location = 1) flat in float v_Ratio;
layout(location = 20) uniform int u_Impostor;

#if defined(LINEAR_DEPTH) && !defined(POINT_DEPTH)
uniform vec3 u_LightPosition;
uniform float u_InverseFar;
#endif

void main() {
    // An impostor casts the sphere's outline: texels whose centre is outside it stay as they are.
    if (u_Impostor != 0) {
        vec2 c = (gl_PointCoord * 2.0 - 1.0) * v_Ratio;
        if (dot(c, c) > 1.0) {
            discard;
        }
    }
#if defined(LINEAR_DEPTH) && !defined(POINT_DEPTH)
    gl_FragDepth = length(v_World - u_LightPosition) * u_InverseFar;
#endif
}
