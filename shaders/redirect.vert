#version 450 core
// Step 3 vertex program (paper Alg. 3, METHOD.md "Step 3"): moves each virtual vertex to its physical position.
// The refinement itself is redirect_map.glsl (the part engines include too); ShaderProgram expands the #include.
// Pairs with scene.frag (same varyings, unlit).
layout(location = 0) in vec3 inPosition;  // virtual, world space
layout(location = 1) in vec2 inMapped;    // p': the global (Bezier) step, baked per face copy
layout(location = 2) in vec2 inUv;
// p'_max and J of this face copy, baked in its home region (RedirectedVertex::localMaxMapped / jacobian): the
// region of p_max's own texel may map it elsewhere (thin walls, folds), so TB does not carry them.
layout(location = 3) in vec2 inLocalMaxMapped;
layout(location = 4) in vec4 inJacobian;  // column-major

uniform bool uRefinement;  // off: the global step alone

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vViewPosition;
out vec3 vNormal;
out vec2 vUv;
// The final physical world position, captured by transform feedback in the tests (RedirectedRenderer::
// capturePositions); the in-shader layout keeps ShaderProgram's plain vertex + fragment linking.
layout(xfb_buffer = 0, xfb_offset = 0, xfb_stride = 12) out vec3 vPhysical;

#include "redirect_map.glsl"

void main() {
    const vec2 topView = uRefinement ? foldvrRefine(inPosition.xz, inMapped, inLocalMaxMapped, inJacobian) : inMapped;
    const vec3 physical = vec3(topView.x, inPosition.y, topView.y);  // the height is kept
    vPhysical = physical;
    const vec4 viewPosition = uView * vec4(physical, 1.0);
    vViewPosition = viewPosition.xyz;
    // Redirected vertices carry no normal and scene.frag is unlit (it ignores vNormal): any constant will do.
    vNormal = vec3(0.0, 1.0, 0.0);
    vUv = inUv;
    gl_Position = uProjection * viewPosition;
}
