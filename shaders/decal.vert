#version 330 core
// Floor decals (foot contacts, flight phases): a disc or a ring lying on the plane y = iCentre.y, one quad per
// instance (triangle strip from gl_VertexID); decal.frag cuts the shape with an anti-aliased edge.
layout(location = 2) in vec4 iCentre;  // xyz, w: outer radius
layout(location = 3) in vec4 iShape;   // x: inner radius (0: a disc)
layout(location = 4) in vec4 iColour;  // rgb, opacity

uniform mat4 uViewProj;

out vec2 vLocal;  // metres from the centre, on the floor
flat out vec2 vRadii;
flat out vec4 vColour;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  float r = iCentre.w * 1.05;  // room for the anti-aliased edge
  vLocal = corner * r;
  vRadii = vec2(iShape.x, iCentre.w);
  vColour = iColour;
  gl_Position = uViewProj * vec4(iCentre.x + vLocal.x, iCentre.y, iCentre.z + vLocal.y, 1.0);
}
