#version 330 core
// The floor rectangle covered by the contact-shadow texture, as a quad on the floor (triangle strip).
uniform mat4 uViewProj;
uniform vec4 uShadowRect;  // x0, z0, 1 / width, 1 / depth
uniform float uFloorHeight;

out vec2 vUv;

void main() {
  vUv = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  vec2 xz = uShadowRect.xy + vUv / uShadowRect.zw;
  gl_Position = uViewProj * vec4(xz.x, uFloorHeight, xz.y, 1.0);
}
