#version 450 core
// Shows a rendered frame in the current framebuffer (a widget's, or an 8-bit target for
// screenshots): tone-mapped as Image::toSrgb8, rows flipped from the frame's top-down order to
// GL's bottom-up one, a preview frame stretched with linear filtering.
#include "tone_mapping.glsl"

layout(binding = 0) uniform sampler2D uFrame;
layout(location = 0) uniform float uExposure;
layout(location = 1) uniform vec3 uBackground;
layout(location = 2) uniform int uTransparentBackground;

in vec2 vUv;
layout(location = 0) out vec4 fragColor;

void main() {
    const vec4 p = texture(uFrame, vec2(vUv.x, 1.0 - vUv.y));
    fragColor = toneMap(p, uExposure, uBackground, uTransparentBackground != 0);
}
