#version 450 core
// The course look's fragments: the interpolated per-vertex colour (course.vert), modulated by
// the texture as GL_MODULATE does, written as it is: display values in [0, 1], no tone mapping
// and no encoding (the stage presents them with a plain copy). The course look's texture arrays
// are GL_RGBA8 (TexelEncoding::Raw): the file's values, filtered and mipmapped as they are, as
// the course's engine sampled them.

layout(location = 1) in vec4 g_Color;
layout(location = 2) in vec2 g_TexCoord;
layout(location = 3) flat in float g_Layer;
layout(location = 4) flat in uint g_Id;

layout(location = 0) out vec4 o_Color;
layout(location = 1) out uint o_Object; // the object id for picking, as mesh.frag writes it

uniform uint u_Highlight; // the selected object's id, 0 = none (mesh.frag)
uniform vec3 u_HighlightColor;
uniform float u_HighlightStrength;

layout(binding = 2) uniform sampler2DArray u_Textures;

void main() {
    vec3 color = g_Color.rgb;
    if (g_Layer >= 0.0) {
        color *= texture(u_Textures, vec3(g_TexCoord, g_Layer)).rgb;
    }
    color = clamp(color, 0.0, 1.0);
    o_Object = g_Id;
    if (g_Id == u_Highlight) {
        color = mix(color, u_HighlightColor, u_HighlightStrength);
    }
    o_Color = vec4(color, 1.0);
}
