#version 300 es
in ivec4 a;
in vec4 p;
flat out int o;
void main() { o = a.x * a.y + a.z; gl_Position = p; }
