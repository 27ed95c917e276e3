#version 450 core
// Step 3 vertex program (paper Alg. 3, METHOD.md "Step 3"): moves each virtual vertex to its physical position.
// The math is the one written out in core/include/foldvr/redirection.h; redirectVertex() is its CPU twin and the
// tests compare the two, so keep them in step. Pairs with scene.frag (same varyings, unlit).
layout(location = 0) in vec3 inPosition;  // virtual, world space
layout(location = 1) in vec2 inMapped;    // p': the global (Bezier) step, baked per face copy
layout(location = 2) in vec2 inUv;
// p'_max and J of this face copy, baked in its home region (RedirectedVertex::localMaxMapped / jacobian): the
// region of p_max's own texel may map it elsewhere (thin walls, folds), so TB does not carry them.
layout(location = 3) in vec2 inLocalMaxMapped;
layout(location = 4) in vec4 inJacobian;  // column-major

// The feature buffer TB, one RGBA32F layer, fetched at the nearest texel (no filtering: p_max belongs to one texel
// and must not be blended with a neighbour's): (density, p_max.x, p_max.y, -).
layout(binding = 1) uniform sampler2DArray uFeatureBuffer;
uniform vec2 uOrigin;      // top-view (x, z) of grid cell (0, 0)'s corner
uniform ivec2 uOffset;     // this buffer's texel (0, 0) is grid cell uOffset (FeatureBuffer::offset)
uniform float uTexelSize;  // metres
uniform ivec2 uSize;       // texels
uniform float uEpsilon;    // metres from p_max to q
uniform float uSMax;       // Eq. 6
uniform bool uRefinement;  // off: the global step alone

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vViewPosition;
out vec3 vNormal;
out vec2 vUv;
// The final physical world position, captured by transform feedback in the tests (RedirectedRenderer::
// capturePositions); the in-shader layout keeps ShaderProgram's plain vertex + fragment linking.
layout(xfb_buffer = 0, xfb_offset = 0, xfb_stride = 12) out vec3 vPhysical;

// FeatureBuffer::texelAt: clamp in float before converting, so points far outside the buffer stay defined.
ivec2 texelAt(vec2 p) {
    return ivec2(clamp(floor((p - uOrigin) / uTexelSize) - vec2(uOffset), vec2(0.0), vec2(uSize - 1)));
}

vec2 refine(vec2 p, vec2 mapped) {
    // FeatureBuffer::covers: outside TB there is no feature information (a clamped fetch would give a local
    // maximum metres away), so the vertex keeps p'.
    const vec2 f = floor((p - uOrigin) / uTexelSize) - vec2(uOffset);
    if (any(lessThan(f, vec2(0.0))) || any(greaterThanEqual(f, vec2(uSize)))) return mapped;
    const ivec2 t = texelAt(p);
    const vec4 a = texelFetch(uFeatureBuffer, ivec3(t, 0), 0);
    const float density = a.x;
    const vec2 pMax = a.yz;
    const vec2 pMaxMapped = inLocalMaxMapped;
    const mat2 J = mat2(inJacobian.xy, inJacobian.zw);  // GLSL mat2 takes columns, matching the column-major storage

    const vec2 fromMax = p - pMax;
    const float len = length(fromMax);
    if (!(density > 0.0) || !(len > 1e-6)) return mapped;

    const vec2 d = uEpsilon * fromMax / len;  // q - p_max
    const vec2 dMapped = J * d;                // q' - p'_max, first order in epsilon
    // W's rotation: the angle from d to dMapped as (cos, sin) * |d||dMapped|. A (numerically) singular J gives
    // dMapped no direction: the vertex keeps p', as redirectVertex() does.
    const float c = dot(d, dMapped), s = d.x * dMapped.y - d.y * dMapped.x;
    const float n = length(vec2(c, s));
    if (!(n > 0.0)) return mapped;
    const mat2 R = mat2(c, s, -s, c) / n;
    vec2 pr = pMaxMapped + R * fromMax;  // W(p)

    // Eq. 6, multiplied out so p' = p'_max (0 / 0) keeps p_r as the division form would.
    if (length(pMaxMapped - pr) > uSMax * length(pMaxMapped - mapped)) pr = (mapped - pMaxMapped) * uSMax + pMaxMapped;
    return mapped + density * (pr - mapped);
}

void main() {
    const vec2 topView = uRefinement ? refine(inPosition.xz, inMapped) : inMapped;
    const vec3 physical = vec3(topView.x, inPosition.y, topView.y);  // the height is kept
    vPhysical = physical;
    const vec4 viewPosition = uView * vec4(physical, 1.0);
    vViewPosition = viewPosition.xyz;
    // Redirected vertices carry no normal and scene.frag is unlit (it ignores vNormal): any constant will do.
    vNormal = vec3(0.0, 1.0, 0.0);
    vUv = inUv;
    gl_Position = uProjection * viewPosition;
}
