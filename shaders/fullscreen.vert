#version 450
// A triangle covering the viewport; vUv is (0, 0) at the bottom-left (GL's convention).
out vec2 vUv;
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  vUv = p;
  gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0);
}
