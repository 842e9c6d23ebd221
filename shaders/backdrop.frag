#version 330 core
// Sky gradient and an infinite checkered floor (y = uFloorHeight) in one pass: each pixel's view ray either
// meets the floor (box-filtered checker, fading into the horizon) or shows the sky. Writes the floor's depth.
in vec2 vNdc;

uniform mat4 uInvViewProj;
uniform mat4 uViewProj;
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
  vec4 nearH = uInvViewProj * vec4(vNdc, -1.0, 1.0);
  vec4 farH = uInvViewProj * vec4(vNdc, 1.0, 1.0);
  vec3 origin = nearH.xyz / nearH.w;
  vec3 dir = normalize(farH.xyz / farH.w - origin);
  vec3 sky = mix(uSkyHorizon, uSkyTop, smoothstep(0.0, 0.5, dir.y));

  // Computed for every pixel, so that the derivatives below are defined.
  float t = (uFloorHeight - origin.y) / min(dir.y, -1e-4);
  vec3 p = origin + dir * max(t, 0.0);
  vec2 uv = p.xz / uTile;
  vec2 w = max(fwidth(uv), vec2(1e-4));
  vec2 i = 2.0 * (abs(fract((uv - 0.5 * w) * 0.5) - 0.5) - abs(fract((uv + 0.5 * w) * 0.5) - 0.5)) / w;
  float checker = 0.5 - 0.5 * i.x * i.y;

  bool hit = uDrawFloor == 1 && dir.y < -1e-4 && t > 0.0;
  if (!hit) {
    fragColour = vec4(sky, 1.0);
    gl_FragDepth = 1.0;
    return;
  }
  vec3 floorColour = mix(uFloorLight, uFloorDark, checker);
  float dist = length(p.xz - uEye.xz);
  float fade = smoothstep(0.35 * uFadeDistance, uFadeDistance, dist);
  fragColour = vec4(mix(floorColour, uSkyHorizon, fade), 1.0);
  vec4 clip = uViewProj * vec4(p, 1.0);
  gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
}
