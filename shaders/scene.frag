#version 450 core
// Unlit base colour (the scenes carry no lighting) plus linear depth in metres along the view axis.
in vec3 vViewPosition;
in vec3 vNormal;
in vec2 vUv;
in float vFog;
in float vAlongMesh;
flat in uint vFaceId;

uniform vec4 uBaseColorFactor;
uniform bool uHasTexture;
uniform bool uAlphaMask;
uniform float uAlphaCutoff;
layout(binding = 0) uniform sampler2D uBaseColorTexture;
uniform vec3 uFogColour;
// On: occlusion by foldvrOcclusionDepth (redirected frames); off: the usual depth (the scene as it is).
uniform bool uFoldvrOcclusionAlongMesh;
uniform float uFoldvrOcclusionSlack;  // metres (foldvrOcclusionDepth)

#include "redirect_map.glsl"

layout(location = 0) out vec4 outColor;
layout(location = 1) out float outLinearDepth;
layout(location = 2) out uint outFaceId;  // RenderTarget's face-id attachment (dropped where none is bound)

void main() {
    vec4 color = uBaseColorFactor;
    if (uHasTexture) color *= texture(uBaseColorTexture, vUv);
    if (uAlphaMask && color.a < uAlphaCutoff) discard;
    // All fog: the face is beyond the fog's end. It is not drawn, so that it hides nothing (a face far from M that
    // the map throws across the view would otherwise stand in it as a grey slab); docs/method.md.
    if (vFog >= 0.999) discard;
    outColor = vec4(mix(color.rgb, uFogColour, vFog), 1.0);
    outLinearDepth = -vViewPosition.z;
    outFaceId = vFaceId;
    gl_FragDepth = uFoldvrOcclusionAlongMesh ? foldvrOcclusionDepth(length(vViewPosition), vAlongMesh, uFoldvrOcclusionSlack) : gl_FragCoord.z;
}
