// (lighting.glsl is prepended, with the #version line.)
// A disc (inner radius 0) or ring on the floor, lit as an upward-facing surface; alpha carries the edge coverage.
in vec2 vLocal;
flat in vec2 vRadii;  // inner, outer
flat in vec4 vColour;

uniform vec3 uViewDir;  // towards the eye (unit)

out vec4 fragColour;

void main() {
  float r = length(vLocal);
  float outside = max(r - vRadii.y, vRadii.x > 0.0 ? vRadii.x - r : -1e9);  // signed distance to the shape
  float coverage = clamp(0.5 - outside / max(fwidth(r), 1e-9), 0.0, 1.0);
  if (coverage <= 0.0) discard;
  fragColour = vec4(shade(vColour.rgb, vec3(0.0, 1.0, 0.0), uViewDir), vColour.a * coverage);
}
