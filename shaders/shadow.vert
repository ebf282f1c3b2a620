#version 330 core
// Soft blob shadows: one ground quad per shadow, `local` in [-1, 1]^2 across it.
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 local;
uniform mat4 viewProjection;
out vec2 vsLocal;
void main() {
    vsLocal = local;
    gl_Position = viewProjection * vec4(position, 1.0);
}
