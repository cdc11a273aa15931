#version 450 core
// Forward shading's background (with an environment map): one triangle over the whole viewport at the far plane
// (reversed depth 0), which the depth test (equal) keeps to the pixels no surface covers.
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));  // (0,0), (2,0), (0,2)
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
