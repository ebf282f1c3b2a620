#version 330 core
// Simple studio lighting: sky/ground hemisphere ambient, one key light, a soft rim; linear colour
// in, sRGB-ish out (the viewport target is plain RGBA8).
in vec3 vsWorld;
in vec3 vsNormal;
in vec3 vsColor;
uniform vec3 eye;
out vec4 fragColor;

void main() {
    vec3 n = normalize(vsNormal);
    vec3 v = normalize(eye - vsWorld);
    if (dot(n, v) < 0.0) n = -n;   // thin or inverted parts of user meshes stay lit
    vec3 key = normalize(vec3(0.45, 0.8, 0.55));
    float hemi = 0.5 + 0.5 * n.y;
    vec3 ambient = mix(vec3(0.16, 0.15, 0.14), vec3(0.36, 0.38, 0.44), hemi);
    float diffuse = max(dot(n, key), 0.0);
    float specular = pow(max(dot(n, normalize(key + v)), 0.0), 32.0) * 0.18;
    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.25;
    vec3 linear = vsColor * (ambient + 0.85 * diffuse) + vec3(specular + rim);
    fragColor = vec4(pow(linear, vec3(1.0 / 2.2)), 1.0);
}
