// (lighting.glsl is prepended, with the #version line.)
// Ray-cast capsule (a sphere when both ends coincide) in view space, the eye at the origin. The distance of the
// pixel's ray from the axis segment, minus the radius, is a signed distance to the silhouette: it gives the edge
// coverage, carried in alpha (alpha-to-coverage in the opaque pass, blending for ghosts), and for edge pixels
// that just miss, the closest point stands in for the hit so the rim shades smoothly.
in vec3 vViewPos;
flat in vec3 vA;
flat in vec3 vB;
flat in float vRadius;
flat in vec4 vColour;

uniform mat4 uView;
uniform mat4 uProjection;

out vec4 fragColour;

void main() {
  vec3 d = normalize(vViewPos);
  vec3 ba = vB - vA;
  float baba = dot(ba, ba), bd = dot(ba, d), ad = dot(vA, d), aba = dot(vA, ba);
  float denom = baba - bd * bd;  // 0 for a sphere or an axis along the ray
  bool sideways = baba > 0.0 && denom > 1e-9 * baba;
  vec3 end = dot(vB, d) < ad ? vB : vA;  // a sphere, or an axis along the ray: the nearer end
  vec3 q = sideways ? vA + clamp((bd * ad - aba) / denom, 0.0, 1.0) * ba : end;  // axis point nearest the ray
  vec3 nearest = dot(q, d) * d;
  float dist = length(nearest - q) - vRadius;
  float coverage = clamp(0.5 - dist / max(fwidth(dist), 1e-9), 0.0, 1.0);
  if (coverage <= 0.0) discard;

  // The hit: exact ray-capsule intersection (after Inigo Quilez), the ray from the origin: the side of the
  // infinite cylinder, then the end sphere on the side where that hit falls outside the segment.
  float r2 = vRadius * vRadius;
  float t = -1.0, y = 0.0;
  bool useEnd = !sideways;
  if (sideways) {
    float b = aba * bd - baba * ad;
    float c = baba * dot(vA, vA) - aba * aba - r2 * baba;
    float h = b * b - denom * c;
    if (h >= 0.0) {
      t = (-b - sqrt(h)) / denom;
      y = t * bd - aba;
      if (y <= 0.0 || y >= baba) {
        useEnd = true;
        end = y <= 0.0 ? vA : vB;
      }
    }
  }
  if (useEnd) {
    float b = dot(d, end);
    float h = b * b - (dot(end, end) - r2);
    t = h >= 0.0 ? b - sqrt(h) : -1.0;
  }
  vec3 p = t > 0.0 ? t * d : nearest;  // edge pixels that just miss: the ray's point nearest the axis
  if (baba > 0.0) q = vA + clamp(dot(p - vA, ba) / baba, 0.0, 1.0) * ba;
  vec3 nView = normalize(p - q);
  mat3 toWorld = transpose(mat3(uView));
  vec3 n = toWorld * nView;
  vec3 v = toWorld * (-d);
  // Window depth of p: clip z = P[2][2] z + P[3][2], clip w = -z (a perspective projection).
  gl_FragDepth = 0.5 * (uProjection[2][2] * p.z + uProjection[3][2]) / -p.z + 0.5;
  fragColour = vec4(shade(vColour.rgb, n, v), vColour.a * coverage);
}
