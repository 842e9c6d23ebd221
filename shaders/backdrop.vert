#version 330 core
// A triangle covering the screen, from gl_VertexID alone (no vertex buffer). vRay is the world-space view ray
// through the pixel (unnormalised; its view-space z is -1), linear in screen position so it interpolates exactly.
uniform vec3 uRight;    // camera right * tan(fovX / 2)
uniform vec3 uUp;       // camera up * tan(fovY / 2)
uniform vec3 uForward;  // camera forward (unit)

out vec3 vRay;

void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  vRay = uForward + p.x * uRight + p.y * uUp;
  gl_Position = vec4(p, 0.0, 1.0);
}
