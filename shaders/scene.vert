#version 450 core
// Draws scene triangles in world space; the fragment stage needs the view-space position for linear depth.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vViewPosition;
out vec3 vNormal;
out vec2 vUv;
out float vFog;         // the scene as it is has no fog
out float vAlongMesh;   // and no distance along M
flat out uint vFaceId;  // and no face ids (0)

void main() {
    vec4 viewPosition = uView * vec4(inPosition, 1.0);
    vViewPosition = viewPosition.xyz;
    vNormal = inNormal;
    vUv = inUv;
    vFog = 0.0;
    vAlongMesh = 0.0;
    vFaceId = 0u;
    gl_Position = uProjection * viewPosition;
}
