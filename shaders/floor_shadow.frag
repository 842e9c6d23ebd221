#version 330 core
// Multiplies the floor by the contact-shadow texture (blending: dst * src).
in vec2 vUv;

uniform sampler2D uShadow;

out vec4 fragColour;

void main() {
  fragColour = vec4(vec3(texture(uShadow, vUv).r), 1.0);
}
