#version 330 core
// 1 - shadow, combined with MIN blending: the union of soft blobs, never darker than the darkest one.
in vec2 vLocal;
in float vStrength;

out vec4 fragColour;

void main() {
  float d2 = dot(vLocal, vLocal);
  if (d2 > 1.0) discard;
  // (1 - d2)^4: within 0.025 of the Gaussian-like exp(-3.5 d2) (1 - d2), without exp (costly on llvmpipe).
  float f = 1.0 - d2;
  f *= f;
  float shade = vStrength * f * f;
  fragColour = vec4(1.0 - shade, 0.0, 0.0, 1.0);
}
