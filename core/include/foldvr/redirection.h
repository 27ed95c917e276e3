#pragma once
// Step 3 data (METHOD.md "Step 3", paper Alg. 3), built once per folding M' and shared by the CPU reference and
// the GL renderer (renderer/redirected_renderer.h, shaders/redirect.vert), which must compute the same thing:
//
//  * Tessellation: scene faces are first cut to top-view edges no longer than about a quad
//    (tessellateForRedirection), so that each piece's home quads lie under it and it follows the curved map.
//  * Global step: every scene face gets a home region (the quads it belongs to, BezierMap::homeRegion of its
//    centroid); a face whose vertices lie near far-apart regions is copied once per region. Each copy's vertices
//    carry their Bezier-mapped top-view position p' (BezierMap::mapFrom(home, p)): view-independent, so computed
//    once, offline.
//  * Feature buffer TB over the scene's top view: per texel, the feature density (f clamped to [R_min, R_max] and
//    normalised to [0, 1]) and the position p_max of the local maximum of f in a square window (local_max_window).
//    The paper renders TB per frame around the viewpoint: featureBufferAround does lines 2-4 (local maxima,
//    density) per frame over a window around the user from this buffer's top view of f (line 1; f is baked and
//    static), giving exactly this buffer's values there; the renderers upload that window each frame.
//  * Per vertex copy, also offline: p'_max(vertex) = BezierMap::mapFrom(a, p_max) and J(vertex), the Jacobian
//    of mapFrom(a, .) at p_max, with p_max TB's local maximum at the vertex's texel and a =
//    BezierMap::mapFromQuad(home, p) the quad whose piece of the map gives p' (mapFrom(a, p) == mapFrom(home, p)).
//    They are taken in the copy's own piece, like p': a copy drawn across a region split (a thin wall, a fold) must
//    not be pulled toward where another region maps p_max.
//  * Vertex program (per vertex, per frame): with p the vertex's virtual top-view position and TB sampled at p
//    (nearest texel): if density > 0 and |p - p_max| > 1e-6 m:
//        q  = p_max + epsilon * (p - p_max) / |p - p_max|            (epsilon from p_max toward p)
//        q' = p'_max(vertex) + J(vertex) (q - p_max)                 (the map of q, to first order in epsilon)
//        W  = the rigid 2D map taking p_max -> p'_max and the direction (q - p_max) -> (q' - p'_max)
//        p_r = W(p)
//        if |p'_max - p_r| / |p'_max - p'| > S_max:  p_r = (p' - p'_max) * S_max + p'_max       (Eq. 6)
//        final = p' + density * (p_r - p')
//    else final = p' (also where p lies outside TB, FeatureBuffer::covers). The height y is kept. Without
//    refinement, final = p'.
#include <cstdint>
#include <vector>

#include <glm/mat2x2.hpp>
#include <glm/vec2.hpp>
#include <glm/ext/vector_int2.hpp>
#include <glm/vec3.hpp>

#include "foldvr/parameters.h"
#include "foldvr/scene.h"

namespace foldvr {

class BezierMap;
class Context;
class NavMesh;
struct Atlas;
struct FeatureMap;
struct Scene;

struct FeatureBuffer {
    glm::dvec2 origin{0.0};  // top-view (x, z) of grid cell (0, 0)'s corner
    // This buffer's texel (x, y) is grid cell (x + offset.x, y + offset.y): 0 for the whole-scene buffer, the
    // window's corner cell for a per-frame window (featureBufferAround), so that both find a point's texel by the
    // same arithmetic (floor((p - origin) / texelSize)) and agree bit for bit on points on texel borders.
    glm::ivec2 offset{0};
    double texelSize = 0.05; // metres (1 / RenderParameters::featureBufferTexelsPerMetre)
    int width = 0, height = 0;
    std::vector<float> density;          // [0, 1]
    std::vector<glm::vec2> localMax;     // p_max, virtual top view
    // map(p_max) and BezierMap::jacobian(p_max): the values in p_max's OWN home region, which is not the region of
    // every face copy drawn over this texel. Diagnostics only; the vertex program uses the per-copy
    // RedirectedVertex::localMaxMapped / jacobian instead (buildRedirectedScene reuses these where they agree).
    std::vector<glm::vec2> localMaxMapped;  // map(p_max)
    std::vector<glm::vec4> jacobian;        // J of map(.) at p_max, column-major (J[0][0], J[0][1], J[1][0], J[1][1])
    // f seen from above per texel (Alg. 3 line 1: the maximum f of the surface points over the texel), -1 where no
    // surface lies; what density and localMax are computed from. Empty in a per-frame window.
    std::vector<float> topView;
    // Nearest texel of top-view point p, clamped to the buffer.
    size_t texelAt(glm::dvec2 p) const;
    // Whether p lies on the buffer (not clamped): outside it there is no feature information, and a clamped
    // lookup would give a local maximum metres away from p, so the vertex program leaves such vertices at p'.
    bool covers(glm::dvec2 p) const;
};

// The per-frame feature buffer TB around the user (Alg. 3 lines 2-4): the texels of `global` (aligned with its
// grid) within a square of half-side `radius` metres around `centre`, clipped to `global`, with density and p_max
// recomputed from global.topView: the local maximum searched over the window's texels plus half the local-maximum
// window around them, so every texel gets exactly global's p_max and density. (f is baked and static, so the
// top view of f itself, line 1, is global.topView; lines 2-4 run per frame.) `out` keeps its storage between
// frames; localMaxMapped and jacobian stay empty (the vertices carry theirs). An empty global gives an empty window.
void featureBufferAround(const FeatureBuffer& global, glm::dvec2 centre, double radius, const RenderParameters& parameters,
                         FeatureBuffer& out);

struct RedirectedVertex {
    glm::vec3 position{0.0f};  // virtual, world space
    glm::vec2 mapped{0.0f};    // p' of this face copy (global step)
    glm::vec2 uv{0.0f};        // the scene's TEXCOORD_0
    // p'_max of this copy: BezierMap::mapFrom(mapFromQuad(home, p), p_max), p_max = TB's localMax at the vertex's
    // texel (the header comment says why not mapFrom(home, p_max)).
    glm::vec2 localMaxMapped{0.0f};
    // J of that map at p_max, column-major (J[0][0], J[0][1], J[1][0], J[1][1]): BezierMap::jacobian(p_max)
    // where mapFrom(home, p_max) equals map(p_max) (within 1e-9 m, the same region there), otherwise a central
    // difference of mapFrom(home, .) with a 1e-4 m step. Zero (the default) is singular: the refinement then leaves
    // the vertex at p'.
    glm::vec4 jacobian{0.0f};
};

// A run of triangles (3 vertices each, not indexed) of one material and one home quad.
struct RedirectedBatch {
    std::uint32_t firstVertex = 0, vertexCount = 0;
    int range = 0;     // Scene::ranges entry it came from (material, UVs)
    int homeQuad = 0;  // the quad of M whose region this copy belongs to
};

struct RedirectedScene {
    std::vector<RedirectedVertex> vertices;
    std::vector<RedirectedBatch> batches;  // ordered by home quad, then range
    FeatureBuffer featureBuffer;
    size_t copiedFaces = 0;  // faces drawn more than once (near far-apart regions)
    // Triangle counts: the scene's, and after tessellateForRedirection (before copies).
    size_t sceneTriangles = 0, tessellatedTriangles = 0;
    double maxEdgeLength = 0.0;  // metres: the tessellation's top-view edge limit (see maxTessellationEdge)
    // Vertex copies whose p_max lies across a seam of the copy's map (p'_max further than |p_max - p| / 2 from its
    // first-order prediction p' + J (p_max - p)): they get J = 0, so the refinement leaves them at p'.
    size_t seamVertices = 0;
};

// Scene triangles cut so that no top-view (x, z) edge is longer than `maxEdge` metres (tessellate_triangles.cpp).
// Why: a face is assigned to quads and mapped by its vertices only, so a floor triangle much larger than a quad gets
// one home quad (and vanishes whenever that quad is beyond the geodesic radius) and is mapped as a flat triangle
// where the Bezier map bends. Edges are halved at their midpoints while longer than maxEdge (longest first); whether
// an edge is cut depends on that edge alone, so triangles sharing an edge (by index) cut it alike: no T-junctions,
// no cracks. Vertical extent is never cut (the map keeps y). A triangle that would need more than maxPieces pieces
// stops there (counted in `capped`), which bounds the memory for huge faces (skyboxes, terrain far away).
struct TessellatedTriangles {
    std::vector<SceneVertex> vertices;    // the scene's vertices, then the added midpoints
    std::vector<std::uint32_t> indices;   // three per triangle, ranges in order
    std::vector<int> rangeOfTriangle;     // Scene::ranges entry of each triangle
    size_t capped = 0;                    // scene triangles left with edges longer than maxEdge
};
inline constexpr size_t kMaxTessellationPieces = 1 << 15;
TessellatedTriangles tessellateForRedirection(const Scene& scene, double maxEdge, size_t maxPieces = kMaxTessellationPieces);
// The edge limit buildRedirectedScene uses: the median over M's quads of their longest top-view edge, so a face
// piece is never wider than about one quad (its vertices lie in its home quad or next to it).
double maxTessellationEdge(const NavMesh& navmesh);

RedirectedScene buildRedirectedScene(const Scene& scene, const NavMesh& navmesh, const BezierMap& map, const Atlas& atlas,
                                     const FeatureMap& featureMap, const RenderParameters& parameters, Context& context);

// The vertex program above on the CPU: the physical position (x', y, z') of one vertex.
glm::vec3 redirectVertex(const RedirectedVertex& vertex, const FeatureBuffer& tb, const RenderParameters& parameters);

// Quads of M whose centroid lies within `radius` metres of `start` measured along M (shortest paths through
// face adjacency, centroid to centroid), starting from `startQuad`; ascending. The faces drawn around the user.
std::vector<int> quadsWithinGeodesicRadius(const NavMesh& navmesh, int startQuad, glm::dvec2 start, double radius);

}  // namespace foldvr
