#version 330 core
// Pass 0 writes 1 - shadow into destination alpha with MIN blending (the union of soft blobs, never darker than
// the darkest one); pass 1 multiplies the colour by that alpha and resets it to 1 (see renderer.cpp).
in vec2 vLocal;
in float vStrength;

uniform int uApply;

out vec4 fragColour;

void main() {
  float d2 = dot(vLocal, vLocal);
  if (d2 > 1.0) discard;
  if (uApply == 1) {
    fragColour = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  float shade = vStrength * exp(-3.5 * d2) * (1.0 - d2);
  fragColour = vec4(0.0, 0.0, 0.0, 1.0 - shade);
}
