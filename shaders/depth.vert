#version 450
// Depth-only views from light samples: positions only.
layout(location = 0) in vec3 inPosition;
uniform mat4 uViewProj;
void main() { gl_Position = uViewProj * vec4(inPosition, 1.0); }
