#version 450 core
// The shadow pass's depth. Plain: the rasterised depth (a directional light's orthographic
// projection, already linear). Variant LINEAR_DEPTH (spot and point lights): the distance to the
// light over the map's far distance, so that the lookup's bias is in world units everywhere.

layout(location = 0) in vec3 v_World;

#ifdef LINEAR_DEPTH
uniform vec3 u_LightPosition;
uniform float u_InverseFar;
#endif

void main() {
#ifdef LINEAR_DEPTH
    gl_FragDepth = length(v_World - u_LightPosition) * u_InverseFar;
#endif
}
