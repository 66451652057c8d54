#version 450 core
// The shadow pass: mesh vertices into a light's clip space. The world matrices arrive as the same
// per-instance attributes as mesh.vert's (locations 3-6, divisor 1, base instance = the run's
// first slot).

layout(location = 0) in vec3 a_Position;
layout(location = 2) in vec2 a_TexCoord;
layout(location = 3) in mat4 a_World;

uniform mat4 u_LightViewProjection; // world -> the light's clip space
#ifdef POINT_DEPTH
// Impostors only, into a distance map (shadow_depth.frag's LINEAR_DEPTH): a point has one
// distance, its centre's, given as its clip z so that it is the rasterised depth.
uniform vec3 u_LightPosition;
uniform float u_InverseFar;
#endif
#ifdef IMPOSTOR
// The programs can draw sphere impostors (the shadow pass compiles them so): where u_Impostor is
// 1 the vertex is one, a point sized as mesh.vert's (impostor.vert, linked in).
layout(location = 20) uniform int u_Impostor;
uniform float u_PointScale; // the map's texels per clip-space unit
vec3 impostor_point(float model_radius, mat4 world, float pixels_per_clip_unit, float clip_w);
#endif

layout(location = 0) out vec3 v_World;
layout(location = 1) flat out float v_Ratio; // impostors: the point's size over the diameter

void main() {
    vec4 p = a_World * vec4(a_Position, 1.0);
    v_World = p.xyz;
    gl_Position = u_LightViewProjection * p;
    v_Ratio = 1.0;
#ifdef IMPOSTOR
    if (u_Impostor != 0) {
        vec3 point = impostor_point(a_TexCoord.x, a_World, u_PointScale, gl_Position.w);
        gl_PointSize = point.y;
        v_Ratio = point.z;
    }
#endif
#ifdef POINT_DEPTH
    // Window depth = z / w / 2 + 1 / 2 (depth range 0..1).
    gl_Position.z = (2.0 * length(p.xyz - u_LightPosition) * u_InverseFar - 1.0) * gl_Position.w;
#endif
}
