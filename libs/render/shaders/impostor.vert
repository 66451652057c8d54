#version 450 core
// Sphere impostors' points (renderer_impl.hpp, impostor_level): a library of one function,
// linked into the programs that draw impostors (mesh.vert's IMPOSTOR variant, the shadow pass's
// depth programs), so that the camera and the shadow maps size a point by one rule. The mesh is one
// vertex, the centre of its volume sphere, with the sphere's radius in model units in its texture
// coordinate u.
//
// Returns the radius scaled as `world` scales volume (world units, which are view units too: the
// views are rigid); the point's size in pixels of its target, as wide as the sphere and at least
// one; and that size over the sphere's diameter (above 1 for a sphere under a pixel, drawn on a
// point of one pixel: the fragment shaders scale the point's coordinates by it to find the
// outline). `pixels_per_clip_unit`: the target's pixels per clip-space unit; `clip_w`: the
// vertex's clip w.
vec3 impostor_point(float model_radius, mat4 world, float pixels_per_clip_unit, float clip_w) {
    float radius = model_radius * pow(abs(determinant(mat3(world))), 1.0 / 3.0);
    float diameter = max(2.0 * radius * pixels_per_clip_unit / clip_w, 1e-6);
    float size = max(diameter, 1.0);
    return vec3(radius, size, size / diameter);
}
