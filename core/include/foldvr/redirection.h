#pragma once
// Step 3 data (METHOD.md "Step 3", paper Alg. 3), built once per folding M' and shared by the CPU reference and
// the GL renderer (renderer/redirected_renderer.h, shaders/redirect.vert), which must compute the same thing:
//
//  * Global step: every scene face gets a home region (the quads it belongs to, BezierMap::homeRegion of its
//    centroid); a face whose vertices lie near far-apart regions is copied once per region. Each copy's vertices
//    carry their Bezier-mapped top-view position p' (BezierMap::mapFrom(home, p)): view-independent, so computed
//    once, offline.
//  * Feature buffer TB over the scene's top view: per texel, the feature density (f clamped to [R_min, R_max] and
//    normalised to [0, 1]) and the position p_max of the local maximum of f in a square window (local_max_window).
//    The paper renders TB per frame around the viewpoint; f is baked and static, so the buffer around any viewpoint
//    is a window of this one, built once.
//  * Per vertex copy, also offline: p'_max(vertex) = BezierMap::mapFrom(home, p_max) and J(vertex), the Jacobian
//    of mapFrom(home, .) at p_max, with p_max TB's local maximum at the vertex's texel. They are taken in the copy's
//    home region, like p': a copy drawn across a region split (a thin wall, a fold) must not be pulled toward where
//    another region maps p_max.
//  * Vertex program (per vertex, per frame): with p the vertex's virtual top-view position and TB sampled at p
//    (nearest texel): if density > 0 and |p - p_max| > 1e-6 m:
//        q  = p_max + epsilon * (p - p_max) / |p - p_max|            (epsilon from p_max toward p)
//        q' = p'_max(vertex) + J(vertex) (q - p_max)                 (the map of q, to first order in epsilon)
//        W  = the rigid 2D map taking p_max -> p'_max and the direction (q - p_max) -> (q' - p'_max)
//        p_r = W(p)
//        if |p'_max - p_r| / |p'_max - p'| > S_max:  p_r = (p' - p'_max) * S_max + p'_max       (Eq. 6)
//        final = p' + density * (p_r - p')
//    else final = p'. The height y is kept. Without refinement, final = p'.
#include <cstdint>
#include <vector>

#include <glm/mat2x2.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "foldvr/parameters.h"

namespace foldvr {

class BezierMap;
class Context;
class NavMesh;
struct Atlas;
struct FeatureMap;
struct Scene;

struct FeatureBuffer {
    glm::dvec2 origin{0.0};  // top-view (x, z) of texel (0, 0)'s corner
    double texelSize = 0.05; // metres (1 / RenderParameters::featureBufferTexelsPerMetre)
    int width = 0, height = 0;
    std::vector<float> density;          // [0, 1]
    std::vector<glm::vec2> localMax;     // p_max, virtual top view
    // map(p_max) and BezierMap::jacobian(p_max): the values in p_max's OWN home region, which is not the region of
    // every face copy drawn over this texel. Diagnostics only; the vertex program uses the per-copy
    // RedirectedVertex::localMaxMapped / jacobian instead (buildRedirectedScene reuses these where they agree).
    std::vector<glm::vec2> localMaxMapped;  // map(p_max)
    std::vector<glm::vec4> jacobian;        // J of map(.) at p_max, column-major (J[0][0], J[0][1], J[1][0], J[1][1])
    // Nearest texel of top-view point p, clamped to the buffer.
    size_t texelAt(glm::dvec2 p) const;
};

struct RedirectedVertex {
    glm::vec3 position{0.0f};  // virtual, world space
    glm::vec2 mapped{0.0f};    // p' of this face copy (global step)
    glm::vec2 uv{0.0f};        // the scene's TEXCOORD_0
    // p'_max of this copy: BezierMap::mapFrom(home, p_max), p_max = TB's localMax at the vertex's texel.
    glm::vec2 localMaxMapped{0.0f};
    // J of mapFrom(home, .) at p_max, column-major (J[0][0], J[0][1], J[1][0], J[1][1]): BezierMap::jacobian(p_max)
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
};

RedirectedScene buildRedirectedScene(const Scene& scene, const NavMesh& navmesh, const BezierMap& map, const Atlas& atlas,
                                     const FeatureMap& featureMap, const RenderParameters& parameters, Context& context);

// The vertex program above on the CPU: the physical position (x', y, z') of one vertex.
glm::vec3 redirectVertex(const RedirectedVertex& vertex, const FeatureBuffer& tb, const RenderParameters& parameters);

// Quads of M whose centroid lies within `radius` metres of `start` measured along M (shortest paths through
// face adjacency, centroid to centroid), starting from `startQuad`; ascending. The faces drawn around the user.
std::vector<int> quadsWithinGeodesicRadius(const NavMesh& navmesh, int startQuad, glm::dvec2 start, double radius);

}  // namespace foldvr
