#version 450 core
// Mesh vertices to view space. Per-object data comes as per-instance attributes (divisor 1) from
// the renderer's instance buffer, so one instanced draw covers every object sharing a mesh.

layout(location = 0) in vec3 a_Position;
layout(location = 1) in vec3 a_Normal;
layout(location = 2) in vec2 a_TexCoord;

// Per object: the world matrix, the view-space normal matrix mat3(transpose(inverse(View *
// World))) computed once per object on the CPU, and the object's slot in u_Materials.
layout(location = 3) in mat4 a_World;        // locations 3-6
layout(location = 7) in mat3 a_NormalMatrix; // locations 7-9
layout(location = 10) in int a_Object;

uniform mat4 u_View;
uniform mat4 u_Projection;
#ifdef IMPOSTOR
// Sphere impostors: one point as wide as the mesh's volume sphere (impostor.vert, linked in).
// u_PointScale: the target's pixels per clip-space unit.
uniform float u_PointScale;
vec3 impostor_point(float model_radius, mat4 world, float pixels_per_clip_unit, float clip_w);
#endif

layout(location = 0) out vec3 v_Position; // view space
layout(location = 1) out vec3 v_Normal;   // view space, not normalised
layout(location = 2) out vec2 v_TexCoord;
layout(location = 3) flat out int v_Object;
// Impostors: the sphere's radius in view units, and the point's size over the sphere's diameter
// (above 1 for a sphere under a pixel, drawn on a point of one pixel).
layout(location = 4) flat out vec2 v_Impostor;
// For mesh.geom: -1 where the world matrix mirrors (its triangles turn clockwise), else 1. The
// linker drops it from the programs without the explode stage.
layout(location = 5) flat out float v_Facing;

void main() {
    vec4 view_position = u_View * (a_World * vec4(a_Position, 1.0));
    v_Position = view_position.xyz;
    v_Normal = a_NormalMatrix * a_Normal;
    v_TexCoord = a_TexCoord;
    v_Object = a_Object;
    gl_Position = u_Projection * view_position;
    v_Facing = determinant(mat3(a_World)) < 0.0 ? -1.0 : 1.0;
#ifdef IMPOSTOR
    vec3 point = impostor_point(a_TexCoord.x, a_World, u_PointScale, gl_Position.w);
    gl_PointSize = point.y;
    v_Impostor = point.xz;
#else
    v_Impostor = vec2(0.0);
#endif
}
