#version 450
// The pipeline's floor (Renderer::renderFloorFrame): constants into every target, no reads, so
// a frame with it in the G-buffer and the shade pass costs what the pipeline itself does.
layout(location = 0) out vec4 out0;
layout(location = 1) out vec4 out1;
layout(location = 2) out vec4 out2;
void main() {
  out0 = vec4(0.5, 0.5, 0.5, 1.0);
  out1 = vec4(0.0, 1.0, 0.0, 1.0);
  out2 = vec4(0.5, 0.5, 0.5, 1.0);
}
