#version 450 core
// Unlit base colour (the scenes carry no lighting) plus linear depth in metres along the view axis.
in vec3 vViewPosition;
in vec3 vNormal;
in vec2 vUv;

uniform vec4 uBaseColorFactor;
uniform bool uHasTexture;
uniform bool uAlphaMask;
uniform float uAlphaCutoff;
layout(binding = 0) uniform sampler2D uBaseColorTexture;

layout(location = 0) out vec4 outColor;
layout(location = 1) out float outLinearDepth;

void main() {
    vec4 color = uBaseColorFactor;
    if (uHasTexture) color *= texture(uBaseColorTexture, vUv);
    if (uAlphaMask && color.a < uAlphaCutoff) discard;
    outColor = vec4(color.rgb, 1.0);
    outLinearDepth = -vViewPosition.z;
}
