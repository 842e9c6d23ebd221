#version 330 core
// Instanced spheres (joints) and cylinders (bones, trails, discs) from one unit mesh each.
// Sphere: unit sphere around the origin, scaled by the radius. Cylinder: radius 1 along +z from z = 0 to 1,
// stretched from iStart to iEnd.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 iStart;   // xyz: centre or start, w: radius
layout(location = 3) in vec4 iEnd;     // xyz: end (cylinders)
layout(location = 4) in vec4 iColour;  // rgb, opacity

uniform mat4 uViewProj;
uniform int uCylinder;

out vec3 vWorld;
out vec3 vNormal;
out vec4 vColour;

void main() {
  vec3 world;
  vec3 normal;
  if (uCylinder == 1) {
    vec3 axis = iEnd.xyz - iStart.xyz;
    float len = length(axis);
    vec3 z = len > 1e-6 ? axis / len : vec3(0.0, 1.0, 0.0);
    vec3 helper = abs(z.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 x = normalize(cross(helper, z));
    vec3 y = cross(z, x);
    world = iStart.xyz + x * (aPosition.x * iStart.w) + y * (aPosition.y * iStart.w) + z * (aPosition.z * len);
    normal = x * aNormal.x + y * aNormal.y + z * aNormal.z;
  } else {
    world = iStart.xyz + aPosition * iStart.w;
    normal = aNormal;
  }
  vWorld = world;
  vNormal = normal;
  vColour = iColour;
  gl_Position = uViewProj * vec4(world, 1.0);
}
