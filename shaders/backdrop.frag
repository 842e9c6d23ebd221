#version 330 core
// Sky gradient and an infinite checkered floor (y = uFloorHeight) in one pass: a pixel's view ray either
// meets the floor (checker whose contrast fades with distance, into the horizon colour) or shows the sky.
// Writes no depth: figures are drawn over it. Kept cheap: it covers every pixel (llvmpipe shades on the CPU).
in vec3 vRay;

uniform vec3 uEye;
uniform float uFloorHeight;
uniform float uTile;
uniform int uDrawFloor;
uniform vec3 uSkyTop;
uniform vec3 uSkyHorizon;
uniform vec3 uFloorLight;
uniform vec3 uFloorDark;
uniform float uFadeDistance;

out vec4 fragColour;

void main() {
  if (uDrawFloor == 0 || vRay.y > -1e-5) {
    float up = vRay.y * inversesqrt(dot(vRay, vRay));
    fragColour = vec4(mix(uSkyHorizon, uSkyTop, clamp(2.0 * up, 0.0, 1.0)), 1.0);
    return;
  }
  float t = (uFloorHeight - uEye.y) / vRay.y;
  vec2 d = vRay.xz * t;  // floor point relative to the eye
  vec2 cell = fract((uEye.xz + d) / (2.0 * uTile));
  float checker = (cell.x < 0.5) == (cell.y < 0.5) ? 0.0 : 1.0;
  // Depth along the view direction (vRay has unit forward component): checker contrast fades before the
  // squares get small enough to alias, and the floor fades into the horizon.
  float fade = clamp(t / uFadeDistance, 0.0, 1.0);
  vec3 floorColour = mix(uFloorLight, uFloorDark, checker * (1.0 - fade));
  fragColour = vec4(mix(floorColour, uSkyHorizon, fade * fade), 1.0);
}
