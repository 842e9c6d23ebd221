#version 330 core
// Shared by the mesh and sphere fragment shaders (prepended to them): hemispheric ambient (sky above, warm
// floor bounce below), one directional key light, a soft rim. Vectors in world space, unit length.
uniform vec3 uLightDir;  // towards the light
uniform vec3 uSkyColour;
uniform vec3 uGroundColour;

vec3 shade(vec3 albedo, vec3 n, vec3 v) {
  float hemi = 0.5 + 0.5 * n.y;
  vec3 ambient = mix(uGroundColour, uSkyColour, hemi);
  float diffuse = max(dot(n, uLightDir), 0.0);
  vec3 h = normalize(uLightDir + v);
  // x^40 and x^3 by multiplication (pow is costly on llvmpipe, which shades on the CPU).
  float x = max(dot(n, h), 0.0);
  float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x32 = x8 * x8 * x8 * x8;
  float specular = x32 * x8 * 0.22;
  float e = 1.0 - max(dot(n, v), 0.0);
  float rim = e * e * e * 0.18;
  vec3 colour = albedo * (0.62 * ambient + 0.58 * diffuse * vec3(1.0, 0.97, 0.92)) + vec3(specular) +
                rim * uSkyColour;
  return min(colour, vec3(1.0));
}
