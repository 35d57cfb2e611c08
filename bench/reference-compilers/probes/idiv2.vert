#version 300 es
in ivec4 a;
in vec4 p;
flat out ivec2 o;
void main() { o = (a.xy * a.yz) / a.zw; gl_Position = p; }
