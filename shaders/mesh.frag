// (lighting.glsl is prepended, with the #version line.)
in vec3 vWorld;
in vec3 vNormal;
in vec4 vColour;

uniform vec3 uEye;

out vec4 fragColour;

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  fragColour = vec4(shade(vColour.rgb, n, normalize(uEye - vWorld)), vColour.a);
}
