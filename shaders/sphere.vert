#version 330 core
// Sphere impostors: one camera-facing quad per sphere (triangle strip from gl_VertexID), large enough to hold
// the sphere's perspective silhouette; sphere.frag ray-casts the surface and writes its depth.
layout(location = 2) in vec4 iSphere;  // centre, radius
layout(location = 4) in vec4 iColour;  // rgb, opacity

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vViewPos;
flat out vec4 vSphere;  // view-space centre, radius
flat out vec4 vColour;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  vec3 c = (uView * vec4(iSphere.xyz, 1.0)).xyz;
  float r = iSphere.w;
  float l2 = dot(c, c);
  float extent = r * sqrt(l2 / max(l2 - r * r, 1e-6)) * 1.08;
  vViewPos = c + vec3(corner * extent, 0.0);
  vSphere = vec4(c, r);
  vColour = iColour;
  gl_Position = uProjection * vec4(vViewPos, 1.0);
}
