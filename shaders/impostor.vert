#version 330 core
// Capsule impostors (bones, trail segments) and sphere impostors (joints: a capsule whose ends coincide), one
// quad per instance (triangle strip from gl_VertexID). The quad is built on the image plane around the two end
// spheres' silhouettes (a capsule's outline is the convex hull of theirs) and placed at each end's depth;
// impostor.frag ray-casts the surface and writes its depth. Two triangles per bone instead of a mesh: llvmpipe
// pays per triangle, and a ray-cast capsule is round at any size.
layout(location = 2) in vec4 iStart;   // xyz: one end (world), w: radius
layout(location = 3) in vec4 iEnd;     // xyz: the other end (== iStart.xyz for a sphere)
layout(location = 4) in vec4 iColour;  // rgb, opacity

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vViewPos;
flat out vec3 vA;        // view-space ends
flat out vec3 vB;
flat out float vRadius;
flat out vec4 vColour;

// Half-size of a sphere's silhouette at its centre's depth (conservative, like a sphere impostor's quad).
float extent(vec3 c, float r) {
  float l2 = dot(c, c);
  return r * sqrt(l2 / max(l2 - r * r, 1e-6)) * 1.08;
}

void main() {
  vec3 a = (uView * vec4(iStart.xyz, 1.0)).xyz;
  vec3 b = (uView * vec4(iEnd.xyz, 1.0)).xyz;
  float r = iStart.w;
  bool atB = (gl_VertexID & 1) == 1;
  float side = (gl_VertexID & 2) == 2 ? 1.0 : -1.0;
  float za = max(-a.z, 1e-4), zb = max(-b.z, 1e-4);
  vec2 pa = a.xy / za, pb = b.xy / zb;  // on the plane z = -1
  float ra = extent(a, r) / za, rb = extent(b, r) / zb;
  vec2 axis = pb - pa;
  float len = length(axis);
  vec2 dir = len > 1e-7 ? axis / len : vec2(1.0, 0.0);
  vec2 across = vec2(-dir.y, dir.x) * (side * max(ra, rb));
  vec2 p = (atB ? pb + dir * rb : pa - dir * ra) + across;
  float z = atB ? zb : za;
  vViewPos = vec3(p * z, -z);
  vA = a;
  vB = b;
  vRadius = r;
  vColour = iColour;
  gl_Position = uProjection * vec4(vViewPos, 1.0);
}
