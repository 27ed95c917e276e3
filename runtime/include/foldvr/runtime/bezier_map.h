#pragma once
// The virtual-to-physical map p -> p' of Step 3 (docs/pipeline.md "Step 3"; paper Sect. 3.4, Fig. 5),
// CPU reference. 2D on the top view (x, z); callers keep the height y.
//  - Inside M: each quad carries a quadratic Bezier patch (3x3 net). On M the net reproduces the quad's bilinear map,
//    so (s, t) = inverse bilinear of p; p' = the patch of the folded net M' at (s, t). Neighbouring quads share
//    corners and edge midpoints, so the map is continuous across quads.
//  - Outside M: each quad f of the point's home region extends the map by E_f(q) = patch'_f(c) + Rot_f (q - c), c the
//    point of quad f closest to q, Rot_f the best rotation (2D Procrustes) of f's corners M -> M'. The E_f are blended
//    with smooth partition-of-unity weights that keep little more than the nearest quad (see bezier_map.cpp); at M's
//    boundary the blend collapses onto the quads touching the closest point, so it meets the inside map continuously.
// Part of the runtime library (glm and std only; docs/integration.md): the editor and the player share it.
#include <array>
#include <vector>

#include <glm/mat2x2.hpp>
#include <glm/vec2.hpp>

namespace foldvr {

class QuadMesh;

// A 3x3 control net, point (i, j) at index i + 3 j; i runs along s (corner 0 -> 1), j along t (corner 0 -> 3).
// Corners: 0 = (0,0), 2 = (1,0), 8 = (1,1), 6 = (0,1) are the quad's vertices 0, 1, 2, 3 (faceVertices order).
struct BezierNet {
    std::array<glm::dvec2, 9> p{};
};

// The patch functions (bezier_patch.cpp). `quad` is a quad's 4 corners in faceVertices order.
namespace bezier {
// Net of a quad of M: midpoints = averages of their corners, centre = average of the 4 corners. This is the degree
// elevation of the bilinear map, so the patch equals it exactly.
BezierNet bilinearNet(const std::array<glm::dvec2, 4>& quad);
// Net of M': corners and the 4 edge midpoints given (order: edges 0-1, 1-2, 2-3, 3-0); the centre is the one of the
// bilinearly blended Coons patch of the 4 boundary curves, sum(midpoints)/2 - sum(corners)/4, so that an affine
// image of a bilinear net stays that affine image (and bilinearNet is the special case of averaged midpoints).
BezierNet foldedNet(const std::array<glm::dvec2, 4>& corners, const std::array<glm::dvec2, 4>& midpoints);
glm::dvec2 evaluate(const BezierNet& net, glm::dvec2 st);
// Columns: d/ds and d/dt.
glm::dmat2 derivatives(const BezierNet& net, glm::dvec2 st);
glm::dvec2 bilinear(const std::array<glm::dvec2, 4>& quad, glm::dvec2 st);
// (s, t) with bilinear(quad, st) == p, for a strictly convex quad and p inside it or on its boundary (closed form,
// then Newton polish). For p outside, the root nearest to [0,1]^2 (still an exact inverse where one exists).
glm::dvec2 invertBilinear(const std::array<glm::dvec2, 4>& quad, glm::dvec2 p);
}  // namespace bezier

// A 2D rigid frame x -> rotation * x + translation (rotation = [cos -sin; sin cos]).
struct RigidFrame {
    double cosAngle = 1.0, sinAngle = 0.0;
    glm::dvec2 translation{0.0};
    glm::dvec2 rotate(glm::dvec2 v) const { return {cosAngle * v.x - sinAngle * v.y, sinAngle * v.x + cosAngle * v.y}; }
    glm::dvec2 apply(glm::dvec2 x) const { return rotate(x) + translation; }
};

class BezierMap {
public:
    // foldedVertices: M' positions of all of M's vertices (top view), indexed like M's vertices.
    // foldedMidpoints: the moved interior-edge midpoints (the masses), in NavMesh::interiorEdges() order.
    // Keeps its own copy of what it needs from `mesh` (the mesh may be destroyed afterwards). Every method is const
    // and keeps no cache: one map may be read from many threads.
    BezierMap(const QuadMesh& mesh, std::vector<glm::dvec2> foldedVertices, std::vector<glm::dvec2> foldedMidpoints);

    // p -> p'. Inside M the Bezier map; outside, home region = the nearest quad's region (homeRegion).
    glm::dvec2 map(glm::dvec2 p) const;
    // p -> p' as seen from the region of `homeQuad` (a scene face mapped as a whole uses its one home quad; a face
    // near two regions far apart along M is drawn once per region): the region is that of the quad nearest to p
    // among those joined to homeQuad through quads closer than distance(homeQuad) + margin. So it equals map(p)
    // whenever homeQuad is so joined to the nearest quad (any quad of p's home region near p), and on M within the
    // region it is the Bezier map.
    glm::dvec2 mapFrom(int homeQuad, glm::dvec2 p) const;
    // The quad whose region mapFrom(homeQuad, p) maps p with: the nearest to p among the quads joined to homeQuad
    // as above. mapFrom(mapFromQuad(h, p), p) == mapFrom(h, p); for points x near p, mapFrom(mapFromQuad(h, p), x)
    // follows p's own piece of the map more closely than mapFrom(h, x), which may switch to another region where h
    // is far from p (a face copied across a thin wall). The refinement's p'_max uses it.
    int mapFromQuad(int homeQuad, glm::dvec2 p) const;
    // mapFrom's map once its quad is known: mapAtNearest(mapFromQuad(h, p), p) == mapFrom(h, p), without searching
    // for that quad again.
    glm::dvec2 mapAtNearest(int nearestQuad, glm::dvec2 p) const;
    // What mapFrom(h, p) takes from M alone: the quad it maps with (mapFromQuad) and, off M, the quads it blends
    // with their weights and closest points. Foldings of one M share it (evaluate finds it once for all it
    // scores): mapBlended(blendFrom(h, p), p) == mapFrom(h, p), bit for bit, for the map of any folding of that M.
    struct Blend {
        struct Term {
            int quad;
            double weight;
            glm::dvec2 closest;  // the quad's point nearest to p
        };
        int nearest = -1;
        std::vector<Term> terms;  // empty: p lies in `nearest`, mapped by its patch
    };
    Blend blendFrom(int homeQuad, glm::dvec2 p) const;
    glm::dvec2 mapBlended(const Blend& blend, glm::dvec2 p) const;
    // d p' / d p (columns: d/dx, d/dz). Inside M analytic (chain rule through the inverse bilinear map); outside by
    // central differences of map() (step in metres, see bezier_map.cpp).
    glm::dmat2 jacobian(glm::dvec2 p) const;
    // The quads that p belongs to, ascending: with d = the distance to the nearest quad and
    // margin(d) = max(regionMargin(), d / 2), the quads joined to the nearest quad by a path of edge-adjacent quads
    // all closer than d + 2 margin(d). Two corridors separated by a thin wall are different regions unless they join
    // that close.
    std::vector<int> homeRegion(glm::dvec2 p) const;
    // Whether `quad` lies in the region of `nearestQuad` (the quad nearest to p) at p: the same as searching
    // homeRegion(p), but the search stops once the quad is found.
    bool regionHas(int nearestQuad, glm::dvec2 p, int quad) const;
    // The nearest quad to p (distance 0 inside; lowest index on ties), the home quad map() uses.
    int nearestQuad(glm::dvec2 p) const;
    // The homes p may be drawn from (docs/method.md "Homes chosen per frame"): the quads within `radius` of p whose
    // distance to p is a local minimum over their edge neighbours (ties to the lower index), nearest first, at most
    // `limit` of them. One per approach of M to p: both sides of a thin wall, both arms of a U, both legs of a corner,
    // each path beside an open hall (and each side of a pillar). The nearest quad is always the first (a global
    // minimum is a local one).
    struct NearbyHome {
        int quad;
        double distance;  // metres from p to the quad, 0 inside
    };
    std::vector<NearbyHome> nearbyHomes(glm::dvec2 p, double radius, size_t limit) const;
    // From quad `from`, steps to the edge neighbour nearest to p while one is nearer (ties to the lower index):
    // the nearby home (local minimum) of p on the part of M that `from` lies on.
    int descendToward(int from, glm::dvec2 p) const;
    // Metres from p to quad f in the top view (0 inside).
    double distanceTo(int f, glm::dvec2 p) const { return distance(f, p); }
    // The point of quad f of M nearest to p in the top view (p itself inside it).
    glm::dvec2 closestPointOf(int f, glm::dvec2 p) const {
        glm::dvec2 closest;
        distance(f, p, &closest);
        return closest;
    }

    // Per-quad data for the GLSL port.
    size_t quadCount() const { return quads_.size(); }
    const BezierNet& netM(int f) const { return quads_[size_t(f)].netM; }
    const BezierNet& netFolded(int f) const { return quads_[size_t(f)].netFolded; }
    const RigidFrame& frame(int f) const { return quads_[size_t(f)].frame; }  // Procrustes fit of f's corners
    // Metres: the least margin beyond the nearest distance within which quads form one region, 1.5 x the median
    // quad size (see bezier_map.cpp).
    double regionMargin() const { return margin_; }

private:
    struct Quad {
        std::array<glm::dvec2, 4> corners;  // M, faceVertices order
        BezierNet netM, netFolded;
        RigidFrame frame;
        std::vector<int> neighbours;        // edge-adjacent quads
        glm::dvec2 lo, hi;                  // top-view box in M
        double orientation = 1.0;           // sign of the signed area in (x, z): the side of each edge that is inside
    };
    struct Member {
        int quad;
        double distance;  // from p to the quad, 0 inside
        double path;      // the least, over edge paths from the region's nearest quad, of the largest distance on it
    };

    double distance(int f, glm::dvec2 p, glm::dvec2* closest = nullptr) const;
    bool contains(int f, glm::dvec2 p) const;
    int containingQuad(glm::dvec2 p) const;
    std::vector<int> quadsNear(glm::dvec2 p, double radius) const;  // a superset of quads within radius, ascending
    // Calls visit(f) once for each quad of that superset, in no order; returns how many it visited.
    template <class Visit> size_t forEachQuadNear(glm::dvec2 p, double radius, Visit visit) const;
    double marginAt(double nearestDistance) const;
    // Quads reachable from `from` through quads with path value below `limit` (minimax Dijkstra over edges), in
    // the order found; with `settle`, the search stops once each of those quads has been found (the
    // members found until then are the same, in the same order).
    std::vector<Member> reach(int from, glm::dvec2 p, double limit, const std::vector<int>& settle = {}) const;
    std::vector<Member> region(int nearest, glm::dvec2 p) const;
    // The part of region(nearest, p) that extend weighs: the search stops once every quad near enough to p for a
    // distance weight has been found, instead of passing every quad within the path gate's reach (hundreds where
    // the quads are small and p lies metres off M).
    std::vector<Member> blendRegion(int nearest, glm::dvec2 p) const;
    std::vector<int> quadsWithin(glm::dvec2 p, double radius) const;  // distance below radius, in no order
    glm::dvec2 bezierIn(int f, glm::dvec2 p) const;
    glm::dvec2 extend(int nearest, const std::vector<Member>& region, glm::dvec2 p) const;
    // extend's terms (those of positive weight, in the region's order) and their weighted mean.
    std::vector<Blend::Term> blendTerms(int nearest, const std::vector<Member>& region, glm::dvec2 p) const;
    glm::dvec2 weightedMean(const std::vector<Blend::Term>& terms, glm::dvec2 p) const;

    std::vector<Quad> quads_;
    double margin_ = 0.0;
    double blendBand_ = 0.0;  // metres: b of the blend beyond M (bezier_map.cpp)
    // Uniform grid over the quads' boxes (cells about one quad) for nearest and radius queries.
    glm::dvec2 gridOrigin_{0.0};
    double cellSize_ = 1.0;
    int columns_ = 1, rows_ = 1;
    std::vector<std::vector<int>> cells_;
};

}  // namespace foldvr
