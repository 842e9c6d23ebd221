#version 330 core
// Hemispheric ambient (sky above, warm floor bounce below) + one directional key light + a soft rim.
in vec3 vWorld;
in vec3 vNormal;
in vec4 vColour;

uniform vec3 uEye;
uniform vec3 uLightDir;  // unit, towards the light
uniform vec3 uSkyColour;
uniform vec3 uGroundColour;

out vec4 fragColour;

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(uEye - vWorld);
  vec3 albedo = vColour.rgb;
  float hemi = 0.5 + 0.5 * n.y;
  vec3 ambient = mix(uGroundColour, uSkyColour, hemi);
  float diffuse = max(dot(n, uLightDir), 0.0);
  vec3 h = normalize(uLightDir + v);
  float specular = pow(max(dot(n, h), 0.0), 40.0) * 0.22;
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.18;
  vec3 colour = albedo * (0.62 * ambient + 0.58 * diffuse * vec3(1.0, 0.97, 0.92)) + vec3(specular) +
                rim * uSkyColour;
  fragColour = vec4(min(colour, vec3(1.0)), vColour.a);
}
