#pragma once
// Step 3 data (docs/pipeline.md "Step 3", paper Alg. 3), built once per folding M' and shared by the CPU reference and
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
//  * Vertex program (per vertex, per frame): redirect_vertex.h (runtime), with its GLSL twin.
#include <cstdint>
#include <vector>

#include <glm/mat2x2.hpp>
#include <glm/vec2.hpp>
#include <glm/ext/vector_int2.hpp>
#include <glm/vec3.hpp>

#include "foldvr/core/project/parameters.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/geodesic_quads.h"
#include "foldvr/runtime/home_choice.h"
#include "foldvr/runtime/redirect_vertex.h"

namespace foldvr {

class BezierMap;
class Context;
class NavMesh;
class QuadMesh;
struct Atlas;
struct FeatureMap;
struct Scene;

// A run of triangles (3 vertices each, not indexed) of one material and one home quad.
struct RedirectedBatch {
    std::uint32_t firstVertex = 0, vertexCount = 0;
    int range = 0;     // Scene::ranges entry it came from (material, UVs)
    int homeQuad = 0;  // the quad of M whose region this copy belongs to
};

struct RedirectedScene {
    std::vector<RedirectedVertex> vertices;
    std::vector<RedirectedBatch> batches;  // ordered by home quad, then range
    // Per drawn triangle (vertices / 3): the scene triangle it is a piece (or a copy of a piece) of, so that the
    // pieces of one face and its copies on both sides of a thin wall count as that face in the visitor metrics
    // (visitor_metrics.h): a bend shows other parts of a wall seen in the conventional frame, not other faces.
    std::vector<std::uint32_t> sourceTriangle;
    // Pieces near several parts of M, drawn from one home per frame (docs/method.md "Homes chosen per frame").
    HomeChoices homeChoices;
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
    std::vector<std::uint32_t> sceneTriangleOfTriangle;  // the scene triangle (index / 3 into Scene::indices) cut
    size_t capped = 0;                    // scene triangles left with edges longer than maxEdge
};
inline constexpr size_t kMaxTessellationPieces = 1 << 15;
TessellatedTriangles tessellateForRedirection(const Scene& scene, double maxEdge, size_t maxPieces = kMaxTessellationPieces);
// The edge limit buildRedirectedScene uses: the median over M's quads of their longest top-view edge, so a face
// piece is never wider than about one quad (its vertices lie in its home quad or next to it).
double maxTessellationEdge(const QuadMesh& navmesh);

// TB over M's bounds plus the local-maximum window and a margin for the walls beside the floor: the top view of f
// (Alg. 3 line 1, from the atlas), its density and local maxima. The diagnostics localMaxMapped / jacobian stay
// empty: nothing draws with them, and mapping every local maximum cost half of the preview's start
// (`foldvr bench preview`); mapLocalMaxima fills them where they are wanted.
FeatureBuffer buildFeatureBuffer(const Scene& scene, const NavMesh& navmesh, const Atlas& atlas, const FeatureMap& featureMap,
                                 const RenderParameters& parameters, Context& context);
// Fills tb.localMaxMapped and tb.jacobian: the map and its Jacobian at every texel's p_max, in p_max's own region.
void mapLocalMaxima(FeatureBuffer& tb, const BezierMap& map, Context& context);

// `blends`: the global step's searches beyond M shared with the other foldings of that M (evaluate's), same values.
class MeshSearchCache;
RedirectedScene buildRedirectedScene(const Scene& scene, const NavMesh& navmesh, const BezierMap& map, const Atlas& atlas,
                                     const FeatureMap& featureMap, const RenderParameters& parameters, Context& context,
                                     MeshSearchCache* blends = nullptr);
// The same from a feature buffer already built (a package's: its topView with density and local maxima).
RedirectedScene buildRedirectedScene(const Scene& scene, const QuadMesh& navmesh, const BezierMap& map, FeatureBuffer featureBuffer,
                                     const RenderParameters& parameters, Context& context, MeshSearchCache* blends = nullptr);

}  // namespace foldvr
