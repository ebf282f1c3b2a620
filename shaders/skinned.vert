#version 330 core
// GPU linear-blend skinning: posed = sum_k w_k S[j_k] bind. S (4 columns per joint) comes from a
// texture buffer, so characters of any joint count fit. Positions in world cm.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 color;
layout(location = 3) in uvec4 joints;
layout(location = 4) in vec4 weights;
uniform mat4 viewProjection;
uniform samplerBuffer skinning;
out vec3 vsWorld;
out vec3 vsNormal;
out vec3 vsColor;

mat4 skinMatrix(uint joint) {
    int base = int(joint) * 4;
    return mat4(texelFetch(skinning, base), texelFetch(skinning, base + 1), texelFetch(skinning, base + 2),
                texelFetch(skinning, base + 3));
}

void main() {
    mat4 s = weights.x * skinMatrix(joints.x) + weights.y * skinMatrix(joints.y) + weights.z * skinMatrix(joints.z) +
             weights.w * skinMatrix(joints.w);
    vec4 world = s * vec4(position, 1.0);
    vsWorld = world.xyz;
    vsNormal = mat3(s) * normal;
    vsColor = color;
    gl_Position = viewProjection * world;
}
