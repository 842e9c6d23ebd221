#version 330 core
// Contact-shadow blobs drawn top-down into the floor's shadow texture: one quad per instance
// (x, z, radius, strength), corners from gl_VertexID (triangle strip).
layout(location = 0) in vec4 iBlob;

uniform vec4 uShadowRect;  // x0, z0, 1 / width, 1 / depth

out vec2 vLocal;
out float vStrength;

void main() {
  vec2 c = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  vLocal = c;
  vStrength = iBlob.w;
  vec2 p = (iBlob.xy + c * iBlob.z - uShadowRect.xy) * uShadowRect.zw;
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
