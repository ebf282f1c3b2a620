#version 330 core
in vec2 vsLocal;
out vec4 fragColor;
void main() {
    float r = length(vsLocal);
    fragColor = vec4(0.0, 0.0, 0.0, 0.5 * (1.0 - smoothstep(0.25, 1.0, r)));
}
