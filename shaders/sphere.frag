// (lighting.glsl is prepended, with the #version line.)
// Ray-sphere intersection in view space (the eye at the origin). Alpha carries the edge coverage: with
// alpha-to-coverage (opaque pass) or blending (ghosts) the silhouette is anti-aliased.
in vec3 vViewPos;
flat in vec4 vSphere;
flat in vec4 vColour;

uniform mat4 uView;
uniform mat4 uProjection;

out vec4 fragColour;

void main() {
  vec3 d = normalize(vViewPos);
  vec3 c = vSphere.xyz;
  float r = vSphere.w;
  float b = dot(d, c);
  float disc = b * b - (dot(c, c) - r * r);  // > 0 inside the silhouette
  float coverage = clamp(disc / max(fwidth(disc), 1e-9) + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float t = b - sqrt(max(disc, 0.0));
  vec3 p = t * d;
  vec3 nView = (p - c) / r;
  mat3 toWorld = transpose(mat3(uView));
  vec3 n = normalize(toWorld * nView);
  vec3 v = toWorld * (-d);
  vec4 clip = uProjection * vec4(p, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
  fragColour = vec4(shade(vColour.rgb, n, v), vColour.a * coverage);
}
