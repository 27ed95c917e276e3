#pragma once
// Step 3's detail-preserving vertex program (paper Alg. 3, docs/pipeline.md "Step 3") and its feature buffer TB: the
// part of the redirection a VR application runs every frame. Runtime library (glm and std only); its GLSL twin is
// shaders/redirect_map.glsl (redirectionGlsl()), and the tests compare the two.
//
// Per vertex, per frame, with p the vertex's virtual top-view position and TB sampled at p
// (nearest texel): if density > 0 and |p - p_max| > 1e-6 m:
//     q  = p_max + epsilon * (p - p_max) / |p - p_max|            (epsilon from p_max toward p)
//     q' = p'_max(vertex) + J(vertex) (q - p_max)                 (the map of q, to first order in epsilon)
//     W  = the rigid 2D map taking p_max -> p'_max and the direction (q - p_max) -> (q' - p'_max)
//     p_r = W(p)
//     if |p'_max - p_r| / |p'_max - p'| > S_max:  p_r = (p' - p'_max) * S_max + p'_max       (Eq. 6)
//     final = p' + density * (p_r - p')
// else final = p' (also where p lies outside TB, FeatureBuffer::covers). The height y is kept. Without
// refinement, final = p'.
//
// p'_max(vertex) and J(vertex) are per vertex copy, computed offline (localMaxFrame): p_max is TB's local maximum at
// the vertex's texel, mapped in the piece of the map the vertex itself follows.
#include <array>
#include <cstddef>
#include <vector>

#include <glm/ext/vector_int2.hpp>
#include <glm/mat2x2.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "foldvr/runtime/render_parameters.h"

namespace foldvr {

class BezierMap;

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
    // The vertex's bilinear (s, t) in its copy's home quad of M, clamped to [0, 1]: where the fog reads the distance
    // along M (fogDistanceAlongMesh), continuous across quads since neighbouring quads share their corners.
    glm::vec2 homeST{0.0f};
    // Metres from the vertex to its home quad in the top view (0 on M): the fog adds it to the distance along M,
    // so geometry far beside the paths fades like geometry far along them (docs/method.md "Draw radius and fog").
    float offMesh = 0.0f;
};

// TB's density and local maxima (Alg. 3 lines 2-4) from its topView (line 1), for the whole buffer: what
// featureBufferAround gives per window. `tb` keeps origin, offset, texelSize, width, height and topView; density
// and localMax are (re)written, localMaxMapped and jacobian cleared.
void completeFeatureBuffer(FeatureBuffer& tb, const RenderParameters& parameters);

// p'_max and J for one vertex copy: the map of p_max in the piece of the map that `anchorQuad` gives
// (BezierMap::mapFromQuad(home, p) of the vertex), and the Jacobian there (analytic where that piece is p_max's own
// region, else a central difference with a 1e-4 m step).
struct LocalMaxFrame {
    glm::vec2 mapped{0.0f};
    glm::vec4 jacobian{0.0f};  // column-major
};
LocalMaxFrame localMaxFrame(const BezierMap& map, int anchorQuad, glm::dvec2 pMax);
// Whether p and p_max lie on two sides of a seam of the vertex's map: p'_max further than half of |p_max - p| from
// its first-order prediction p' + J (p_max - p). Such a vertex gets J = 0 (the vertex program keeps it at p').
bool acrossSeam(glm::dvec2 p, glm::dvec2 mapped, glm::dvec2 pMax, const LocalMaxFrame& frame);

// The vertex program on the CPU: the physical position (x', y, z') of one vertex.
glm::vec3 redirectVertex(const RedirectedVertex& vertex, const FeatureBuffer& tb, const RenderParameters& parameters);

// The fog's coordinates of a vertex (its position set) drawn from a home quad with these virtual corners: homeST,
// its clamped bilinear (s, t) there, and offMesh, its top-view distance from the point those give.
void setFogCoordinates(RedirectedVertex& vertex, const std::array<glm::dvec2, 4>& homeCorners);


}  // namespace foldvr
