// FoldVR's detail-preserving refinement (paper Alg. 3, docs/pipeline.md "Step 3"), for inclusion into a vertex shader
// after its #version line (GLSL 4.50 core; redirect.vert includes it, and engines get it from the runtime's
// redirectionGlsl() / foldvr_redirection_glsl()). The math is the one written out in
// runtime/include/foldvr/runtime/redirect_vertex.h; redirectVertex() is its CPU twin and the tests compare the two, so keep
// them in step. Every name starts with foldvr / uFoldvr so it does not clash with the engine's.

// The feature buffer TB, one RGBA32F layer, fetched at the nearest texel (no filtering: p_max belongs to one texel
// and must not be blended with a neighbour's): (density, p_max.x, p_max.y, -). Texture unit 1 unless the engine
// edits the binding.
layout(binding = 1) uniform sampler2DArray uFoldvrFeatureBuffer;
uniform vec2 uFoldvrOrigin;      // top-view (x, z) of grid cell (0, 0)'s corner
uniform ivec2 uFoldvrOffset;     // this buffer's texel (0, 0) is grid cell uFoldvrOffset (FeatureBuffer::offset)
uniform float uFoldvrTexelSize;  // metres
uniform ivec2 uFoldvrSize;       // texels
uniform float uFoldvrEpsilon;    // metres from p_max to q
uniform float uFoldvrSMax;       // Eq. 6

// FeatureBuffer::texelAt: clamp in float before converting, so points far outside the buffer stay defined.
ivec2 foldvrTexelAt(vec2 p) {
    return ivec2(clamp(floor((p - uFoldvrOrigin) / uFoldvrTexelSize) - vec2(uFoldvrOffset), vec2(0.0), vec2(uFoldvrSize - 1)));
}

// p: the vertex's virtual top-view position (x, z); mapped: its p' (global step); localMaxMapped and jacobian
// (column-major): its p'_max and J (RedirectedVertex). Returns the physical top-view position.
vec2 foldvrRefine(vec2 p, vec2 mapped, vec2 localMaxMapped, vec4 jacobian) {
    // FeatureBuffer::covers: outside TB there is no feature information (a clamped fetch would give a local
    // maximum metres away), so the vertex keeps p'.
    const vec2 f = floor((p - uFoldvrOrigin) / uFoldvrTexelSize) - vec2(uFoldvrOffset);
    if (any(lessThan(f, vec2(0.0))) || any(greaterThanEqual(f, vec2(uFoldvrSize)))) return mapped;
    const vec4 a = texelFetch(uFoldvrFeatureBuffer, ivec3(foldvrTexelAt(p), 0), 0);
    const float density = a.x;
    const vec2 pMax = a.yz;
    const mat2 J = mat2(jacobian.xy, jacobian.zw);  // GLSL mat2 takes columns, matching the column-major storage

    const vec2 fromMax = p - pMax;
    const float len = length(fromMax);
    if (!(density > 0.0) || !(len > 1e-6)) return mapped;

    const vec2 d = uFoldvrEpsilon * fromMax / len;  // q - p_max
    const vec2 dMapped = J * d;                      // q' - p'_max, first order in epsilon
    // W's rotation: the angle from d to dMapped as (cos, sin) * |d||dMapped|. A (numerically) singular J gives
    // dMapped no direction: the vertex keeps p', as redirectVertex() does.
    const float c = dot(d, dMapped), s = d.x * dMapped.y - d.y * dMapped.x;
    const float n = length(vec2(c, s));
    if (!(n > 0.0)) return mapped;
    const mat2 R = mat2(c, s, -s, c) / n;
    vec2 pr = localMaxMapped + R * fromMax;  // W(p)

    // Eq. 6, multiplied out so p' = p'_max (0 / 0) keeps p_r as the division form would.
    if (length(localMaxMapped - pr) > uFoldvrSMax * length(localMaxMapped - mapped)) pr = (mapped - localMaxMapped) * uFoldvrSMax + localMaxMapped;
    return mapped + density * (pr - mapped);
}


// The designed cut-off (docs/method.md "Draw radius and fog"). cornerDistances: the distances along M from the user
// to the 4 corners of the vertex's home quad this frame (faceVertices order: (s, t) = (0,0), (1,0), (1,1), (0,1));
// homeST: the vertex's clamped bilinear coordinates in that quad. Bilinear, so two quads sharing an edge agree on it.
float foldvrDistanceAlongMesh(vec4 cornerDistances, vec2 homeST) {
    const float bottom = mix(cornerDistances.x, cornerDistances.y, homeST.x);
    const float top = mix(cornerDistances.w, cornerDistances.z, homeST.x);
    return mix(bottom, top, homeST.y);
}
// 0: clear, 1: all fog; smooth (C1) between fogStart and fogEnd, none when fogEnd <= fogStart.
float foldvrFog(float distanceAlongMesh, float fogStart, float fogEnd) {
    if (!(fogEnd > fogStart)) return 0.0;
    return smoothstep(fogStart, fogEnd, distanceAlongMesh);
}

// Which surface a pixel shows (docs/method.md "Which faces a pixel shows"): the farther of the eye distance and the
// distance along M (plus off M) decides, so a face from another fold, near in P but far along M, stays behind the
// faces of the visitor's own surroundings instead of being thrown across them. The distance along M is first
// brought below the straight distance it may overstate: by up to 8 % (the Dijkstra over quad edges and diagonals,
// geodesicVertexDistances) and one quad's interpolation (slack: medianQuadDiagonal, uFoldvrOcclusionSlack), so
// that where M is straight, near faces keep the eye's order and the identity folding gives the conventional frame.
// Returns a depth-buffer value in [0, 1), monotonic in both and needing no range: d / (d + 1 m).
float foldvrOcclusionDepth(float eyeDistance, float distanceAlongMesh, float slack) {
    const float d = max(eyeDistance, distanceAlongMesh / 1.08 - slack);
    return d / (d + 1.0);
}
