#version 330 core
// Flat colour, premultiplied.
flat in vec4 fColor;
out vec4 fragColor;
void main() { fragColor = vec4(fColor.rgb * fColor.a, fColor.a); }
