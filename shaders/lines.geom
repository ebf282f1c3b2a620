#version 330 core
// Expands each line into a quad `lineWidth` pixels wide (core profiles cap glLineWidth at 1).
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewportSize;   // pixels
uniform float lineWidth;     // pixels
in vec4 vsColor[];
out vec4 vColor;
void main() {
    vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
    // Clip against the near plane so w stays positive.
    if (a.w < 1e-4 && b.w < 1e-4) return;
    if (a.w < 1e-4) a = mix(a, b, (1e-4 - a.w) / (b.w - a.w));
    if (b.w < 1e-4) b = mix(b, a, (1e-4 - b.w) / (a.w - b.w));
    vec2 sa = a.xy / a.w * viewportSize, sb = b.xy / b.w * viewportSize;
    vec2 dir = sb - sa;
    dir = length(dir) > 1e-6 ? normalize(dir) : vec2(1.0, 0.0);
    vec2 n = vec2(-dir.y, dir.x) * lineWidth / viewportSize;
    vColor = vsColor[0]; gl_Position = vec4(a.xy + n * a.w, a.zw); EmitVertex();
    vColor = vsColor[0]; gl_Position = vec4(a.xy - n * a.w, a.zw); EmitVertex();
    vColor = vsColor[1]; gl_Position = vec4(b.xy + n * b.w, b.zw); EmitVertex();
    vColor = vsColor[1]; gl_Position = vec4(b.xy - n * b.w, b.zw); EmitVertex();
    EndPrimitive();
}
