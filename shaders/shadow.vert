#version 330 core
// Contact-shadow blobs: one floor-aligned quad per instance (x, z, radius, strength), corners from gl_VertexID
// (triangle strip).
layout(location = 0) in vec4 iBlob;

uniform mat4 uViewProj;
uniform float uFloorHeight;

out vec2 vLocal;
out float vStrength;

void main() {
  vec2 c = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  vLocal = c;
  vStrength = iBlob.w;
  vec3 p = vec3(iBlob.x + c.x * iBlob.z, uFloorHeight, iBlob.y + c.y * iBlob.z);
  gl_Position = uViewProj * vec4(p, 1.0);
}
