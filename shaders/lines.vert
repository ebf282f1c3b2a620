#version 330 core
// Coloured line segments in world space (cm); lines.geom widens them into screen-space quads.
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
uniform mat4 viewProjection;
out vec4 vsColor;
void main() {
    vsColor = color;
    gl_Position = viewProjection * vec4(position, 1.0);
}
