#version 460
// The conversion into an imported image (passes/present): one triangle that covers the whole target.
void main() {
  const vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);  // (0,0), (2,0), (0,2)
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
