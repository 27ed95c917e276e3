#pragma once
// The folded net of a folding that gives only M''s vertices (the one that keeps walking length), made so that its
// map has no kinks at quad edges (docs/method.md "A map without kinks").
// The Bezier map of M' (bezier_map.h) is a quadratic patch per quad from M''s corners and interior-edge points. With
// the edge points halfway between the corners each quad maps bilinearly, so the map kinks at every quad edge: a
// visitor walking straight on M is led along a physical path that turns by the folding's bend per quad at each edge,
// and the rigid view's turn saws back and forth. Instead, the net is the Bezier form of a quadratic B-spline whose
// control points are the folded quads' centres: edge points and interior corners follow from the quads around them,
// so where four quads meet at a corner the patches join with continuous first derivatives. A B-spline only
// approximates its control points (a bend's image would shorten by about (quad size)^2 / (4 radius)), so the control
// points come from M' corrected until the net's corners are M' again. An affine M' is reproduced exactly; boundary
// vertices keep their folded positions, and an edge across a path one quad wide stays halfway.
// Every net point is an affine combination of nearby folded points.
#include <functional>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/runtime/bezier_map.h"

namespace foldvr {

class NavMesh;

struct FoldedNetPoints {
    std::vector<glm::dvec2> vertices;   // the net's corners, indexed like M's vertices
    std::vector<glm::dvec2> midpoints;  // the net's interior-edge points, in NavMesh::interiorEdges() order
};

// M' mapped bilinearly: its vertices, every edge point halfway between the edge's ends (what a folding that gives only
// vertices maps through when it is not smoothed).
FoldedNetPoints bilinearNet(const NavMesh& navmesh, const std::vector<glm::dvec2>& folded);

// Each quad's Bezier net as BezierMap builds it from `net` (boundary edges halfway), without the map's searches.
std::vector<BezierNet> quadNets(const NavMesh& navmesh, const FoldedNetPoints& net);

// The quads that must be mapped bilinearly for a reason of the caller's (a spring pair the smoothing would crumple),
// given the net so far; asked again after every change until it names none.
using KeepBilinear = std::function<std::vector<size_t>(const FoldedNetPoints&)>;

// `folded`: M' positions of M's vertices. A quad whose smoothed patch would fold over (or shrink to under a quarter of
// the bilinear one's area anywhere), and every quad `keep` names, is mapped bilinearly as `folded` gives it.
FoldedNetPoints smoothFoldedNet(const NavMesh& navmesh, const std::vector<glm::dvec2>& folded, const KeepBilinear& keep = {});

}  // namespace foldvr
