#version 450
// Depth-only: the depth buffer is the output.
void main() {}
