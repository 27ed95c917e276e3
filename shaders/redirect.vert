#version 450 core
// Step 3 vertex program (paper Alg. 3, docs/pipeline.md "Step 3"): moves each virtual vertex to its physical position.
// The refinement itself is redirect_map.glsl (the part engines include too); ShaderProgram expands the #include.
// Pairs with scene.frag (same varyings, unlit).
layout(location = 0) in vec3 inPosition;  // virtual, world space
layout(location = 1) in vec2 inMapped;    // p': the global (Bezier) step, baked per face copy
layout(location = 2) in vec2 inUv;
// p'_max and J of this face copy, baked in its home region (RedirectedVertex::localMaxMapped / jacobian): the
// region of p_max's own texel may map it elsewhere (thin walls, folds), so TB does not carry them.
layout(location = 3) in vec2 inLocalMaxMapped;
layout(location = 4) in vec4 inJacobian;  // column-major
// The vertex's bilinear (s, t) in its copy's home quad, clamped to [0, 1]: the fog interpolates the per-frame
// distances along M of that quad's corners with it, so vertices shared by neighbouring home quads fade alike.
layout(location = 5) in vec2 inHomeST;
// Metres from the vertex to its home quad (0 on M): added to the distance along M, so geometry far beside the
// paths fades too (what the map cannot carry far from M, the fog hides).
layout(location = 6) in float inOffMesh;

uniform bool uRefinement;  // off: the global step alone
// Off: the virtual scene as it is (the conventional frame restricted to the faces drawn, for the visitor metrics).
uniform bool uUnmapped;
// Distances along M of the batch's home quad corners this frame (faceVertices order) and the fog band.
uniform vec4 uFoldvrCornerDistances;
uniform float uFoldvrFogStart;  // metres along M where fading begins
uniform float uFoldvrFogEnd;    // ... and where a face is all fog

// On: a face is drawn only where its scene triangle is marked shown (shaders/shown_faces.comp, from the conventional
// frame's face ids); the others are clipped whole. docs/method.md "Which faces a pixel shows".
uniform bool uFoldvrShownOnly;
layout(std430, binding = 2) readonly buffer FoldvrSourceTriangle { uint foldvrSourceTriangle[]; };
layout(std430, binding = 3) readonly buffer FoldvrShownTriangle { uint foldvrShownTriangle[]; };

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vViewPosition;
out vec3 vNormal;
out vec2 vUv;
out float vFog;
out float vAlongMesh;  // metres along M plus off M (foldvrOcclusionDepth)
flat out uint vFaceId;  // 1 + the triangle's index in RedirectedScene::vertices / 3 (0: no face)
// The final physical world position, captured by transform feedback in the tests (RedirectedRenderer::
// capturePositions); the in-shader layout keeps ShaderProgram's plain vertex + fragment linking.
layout(xfb_buffer = 0, xfb_offset = 0, xfb_stride = 12) out vec3 vPhysical;

#include "redirect_map.glsl"

void main() {
    const vec2 topView = uUnmapped ? inPosition.xz
                       : uRefinement ? foldvrRefine(inPosition.xz, inMapped, inLocalMaxMapped, inJacobian) : inMapped;
    const vec3 physical = vec3(topView.x, inPosition.y, topView.y);  // the height is kept
    vPhysical = physical;
    const vec4 viewPosition = uView * vec4(physical, 1.0);
    vViewPosition = viewPosition.xyz;
    // Redirected vertices carry no normal and scene.frag is unlit (it ignores vNormal): any constant will do.
    vNormal = vec3(0.0, 1.0, 0.0);
    vUv = inUv;
    vAlongMesh = foldvrDistanceAlongMesh(uFoldvrCornerDistances, inHomeST) + inOffMesh;
    vFog = foldvrFog(vAlongMesh, uFoldvrFogStart, uFoldvrFogEnd);
    vFaceId = uint(gl_VertexID / 3) + 1u;
    gl_Position = uProjection * viewPosition;
    // Outside the clip volume at every vertex of the triangle: clipped whole, no fragment.
    if (uFoldvrShownOnly && foldvrShownTriangle[foldvrSourceTriangle[gl_VertexID / 3]] == 0u) gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
}
