#include "foldvr/core/fold/smooth_folded_map.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>
#include <glm/matrix.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/quad_mesh.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

constexpr int kCorrectionRounds = 3;

// The least-squares affine map x -> meanTo + linear (x - meanFrom) taking points `from` to `to`. (A 2 x 2 solve:
// Eigen would do it no better than glm here.)
struct AffineFit {
    glm::dvec2 meanFrom{0.0}, meanTo{0.0};
    glm::dmat2 linear{1.0};
    glm::dvec2 operator()(glm::dvec2 x) const { return meanTo + linear * (x - meanFrom); }
};

// `fallback` is the linear part where the points do not span the plane.
AffineFit fitAffine(const std::vector<glm::dvec2>& from, const std::vector<glm::dvec2>& to, const glm::dmat2& fallback) {
    AffineFit fit;
    for (size_t i = 0; i < from.size(); ++i) {
        fit.meanFrom += from[i] / double(from.size());
        fit.meanTo += to[i] / double(from.size());
    }
    glm::dmat2 xx(0.0), yx(0.0);  // sum x x^T and sum y x^T
    for (size_t i = 0; i < from.size(); ++i) {
        const glm::dvec2 x = from[i] - fit.meanFrom, y = to[i] - fit.meanTo;
        xx += glm::outerProduct(x, x);
        yx += glm::outerProduct(y, x);
    }
    const double scale = xx[0][0] + xx[1][1];
    fit.linear = std::abs(glm::determinant(xx)) > 1e-6 * scale * scale ? yx * glm::inverse(xx) : fallback;
    return fit;
}

// The B-spline net whose control points are the centres of the quads of `control` (M' or M' corrected), with the
// boundary's corners and the edges across one-quad paths from `folded`.
FoldedNetPoints bsplineNet(const NavMesh& navmesh, const std::vector<glm::dvec2>& control, const std::vector<glm::dvec2>& folded) {
    const size_t faces = navmesh.faceCount();
    // Per quad: the corner means in M and M' (the control point) and the quad's own fit.
    std::vector<glm::dvec2> centre(faces);
    std::vector<AffineFit> quadFit(faces);
    for (size_t f = 0; f < faces; ++f) {
        std::vector<glm::dvec2> from, to;
        for (int v : navmesh.faceVertices(int(f))) {
            from.push_back(navmesh.vertex(v));
            to.push_back(control[size_t(v)]);
        }
        quadFit[f] = fitAffine(from, to, glm::dmat2(1.0));
        centre[f] = quadFit[f].meanFrom;  // quadFit[f].meanTo is the control point
    }
    // An interior edge's point: between the two control points where the line through the quads' centres passes
    // the edge's midpoint (the non-uniform B-spline's ratio of the quads' extents), plus the two quads' mean linear
    // map times the midpoint's offset from that line, so that an affine M' gives the image of the midpoint.
    const std::vector<InteriorEdge> edges = navmesh.interiorEdges();
    std::vector<char> boundary(navmesh.vertexCount(), 0);
    for (int v : navmesh.boundaryVertices()) boundary[size_t(v)] = 1;
    FoldedNetPoints out;
    out.midpoints.resize(edges.size());
    std::vector<std::vector<size_t>> edgesAt(navmesh.vertexCount());
    for (size_t e = 0; e < edges.size(); ++e) {
        const InteriorEdge& edge = edges[e];
        edgesAt[size_t(edge.v0)].push_back(e);
        edgesAt[size_t(edge.v1)].push_back(e);
        if (boundary[size_t(edge.v0)] && boundary[size_t(edge.v1)]) {
            // Across a path one quad wide (or a dead end's last quad) no corner can follow the B-spline: halfway.
            out.midpoints[e] = 0.5 * (folded[size_t(edge.v0)] + folded[size_t(edge.v1)]);
            continue;
        }
        const AffineFit &a = quadFit[size_t(edge.face0)], &b = quadFit[size_t(edge.face1)];
        const glm::dvec2 mid = 0.5 * (navmesh.vertex(edge.v0) + navmesh.vertex(edge.v1));
        const glm::dvec2 c0 = centre[size_t(edge.face0)], c1 = centre[size_t(edge.face1)];
        const double span = glm::dot(c1 - c0, c1 - c0);
        // Clamped: on a valid mesh the midpoint lies between the centres; a sliver quad must not extrapolate.
        const double t = span > 0 ? std::clamp(glm::dot(mid - c0, c1 - c0) / span, 0.1, 0.9) : 0.5;
        out.midpoints[e] = (1 - t) * a.meanTo + t * b.meanTo + 0.5 * (a.linear + b.linear) * (mid - (c0 + t * (c1 - c0)));
    }
    // An interior corner: the affine fit of its edges' points, taken at the vertex (at a regular vertex of equal
    // quads, the mean of the four: the B-spline's corner).
    out.vertices = folded;
    for (size_t v = 0; v < navmesh.vertexCount(); ++v) {
        if (boundary[v] || edgesAt[v].size() < 3) continue;
        std::vector<glm::dvec2> from, to;
        glm::dmat2 meanLinear(0.0);
        for (size_t e : edgesAt[v]) {
            from.push_back(0.5 * (navmesh.vertex(edges[e].v0) + navmesh.vertex(edges[e].v1)));
            to.push_back(out.midpoints[e]);
            meanLinear += 0.5 * (quadFit[size_t(edges[e].face0)].linear + quadFit[size_t(edges[e].face1)].linear) / double(edgesAt[v].size());
        }
        out.vertices[v] = fitAffine(from, to, meanLinear)(navmesh.vertex(int(v)));
    }
    return out;
}

BezierNet quadNet(const NavMesh& navmesh, const FoldedNetPoints& net, const std::array<int, 4>& edgeOfSide, size_t f) {
    const std::array<int, 4> vs = navmesh.faceVertices(int(f));
    std::array<glm::dvec2, 4> corners, midpoints;
    for (int k = 0; k < 4; ++k) corners[size_t(k)] = net.vertices[size_t(vs[size_t(k)])];
    for (int k = 0; k < 4; ++k) {
        const int e = edgeOfSide[size_t(k)];
        midpoints[size_t(k)] = e >= 0 ? net.midpoints[size_t(e)] : 0.5 * (corners[size_t(k)] + corners[size_t((k + 1) % 4)]);
    }
    return bezier::foldedNet(corners, midpoints);
}

// The quads whose patch somewhere on a 5 x 5 grid of (s, t) has a Jacobian determinant below a quarter of the
// bilinear patch's there (a fold-over is below 0): the smoothing changes areas by a few per cent where it works.
std::vector<size_t> overfoldedQuads(const std::vector<BezierNet>& smoothNets, const std::vector<BezierNet>& plainNets) {
    std::vector<size_t> bad;
    for (size_t f = 0; f < smoothNets.size(); ++f) {
        bool folds = false;
        for (int i = 0; i <= 4 && !folds; ++i)
            for (int j = 0; j <= 4 && !folds; ++j) {
                const glm::dvec2 st(i / 4.0, j / 4.0);
                const double reference = glm::determinant(bezier::derivatives(plainNets[f], st));
                const double area = glm::determinant(bezier::derivatives(smoothNets[f], st));
                folds = reference > 0 ? area < 0.25 * reference : reference < 0 ? area > 0.25 * reference : false;
            }
        if (folds) bad.push_back(f);
    }
    return bad;
}

std::vector<BezierNet> quadNets(const NavMesh& navmesh, const FoldedNetPoints& net, const std::vector<std::array<int, 4>>& edgeOf) {
    std::vector<BezierNet> out;
    out.reserve(navmesh.faceCount());
    for (size_t f = 0; f < navmesh.faceCount(); ++f) out.push_back(quadNet(navmesh, net, edgeOf[f], f));
    return out;
}

}  // namespace

FoldedNetPoints smoothFoldedNet(const NavMesh& navmesh, const std::vector<glm::dvec2>& folded, const KeepBilinear& keep) {
    FOLDVR_CHECK(folded.size() == navmesh.vertexCount(), "one folded position per navigation-mesh vertex");
    // A B-spline approximates its control points: from M' itself a bend's corners would move inward by about
    // (quad size)^2 / (4 radius). So the control points come from M' corrected until the corners are M' again:
    // rounds of c += M' - corners(c) on the interior vertices, the boundary's control moved as its interior
    // neighbours' are (its corners are M' itself). On a strip of 0.375 m quads bent at 2 m, one round leaves the
    // corners 1.6 mm off M', three rounds under 1 mm (test), the walked length within 0.2 %.
    const QuadMesh& quads = navmesh.quadMesh();
    std::vector<char> boundary(navmesh.vertexCount(), 0);
    for (int v : navmesh.boundaryVertices()) boundary[size_t(v)] = 1;
    std::vector<glm::dvec2> control = folded;
    FoldedNetPoints net = bsplineNet(navmesh, control, folded);
    for (int round = 0; round < kCorrectionRounds; ++round) {
        for (size_t v = 0; v < folded.size(); ++v)
            if (!boundary[v]) control[v] += folded[v] - net.vertices[v];
        for (size_t v = 0; v < folded.size(); ++v) {
            if (!boundary[v]) continue;
            glm::dvec2 shift(0.0);
            int count = 0;
            for (int u : quads.vertexNeighbours(int(v)))
                if (!boundary[size_t(u)]) shift += control[size_t(u)] - folded[size_t(u)], ++count;
            control[v] = folded[v] + (count > 0 ? shift / double(count) : glm::dvec2(0.0));
        }
        net = bsplineNet(navmesh, control, folded);
    }
    // Where a quad's smoothed patch would fold over or nearly (a bend tighter than the quads: the corrected net
    // overshoots), that quad is mapped bilinearly as the folding gives it, and its neighbours are checked again
    // with its net points back. Each round reverts at least one more quad, so it ends.
    const FoldedNetPoints bilinear = bilinearNet(navmesh, folded);
    const std::vector<std::array<int, 4>> edgeOf = interiorEdgeOfQuadSides(navmesh.quadMesh());
    const std::vector<BezierNet> plainNets = quadNets(navmesh, bilinear, edgeOf);
    std::vector<char> reverted(navmesh.faceCount(), 0);
    for (;;) {
        std::vector<size_t> bad = overfoldedQuads(quadNets(navmesh, net, edgeOf), plainNets);
        if (keep)
            for (size_t f : keep(net)) bad.push_back(f);
        bool changed = false;
        for (size_t f : bad) {
            if (reverted[f]) continue;
            reverted[f] = changed = true;
            for (int v : navmesh.faceVertices(int(f))) net.vertices[size_t(v)] = folded[size_t(v)];
            for (int e : edgeOf[f])
                if (e >= 0) net.midpoints[size_t(e)] = bilinear.midpoints[size_t(e)];
        }
        if (!changed) break;
    }
    return net;
}

FoldedNetPoints bilinearNet(const NavMesh& navmesh, const std::vector<glm::dvec2>& folded) {
    FoldedNetPoints out{folded, {}};
    for (const InteriorEdge& e : navmesh.interiorEdges()) out.midpoints.push_back(0.5 * (folded[size_t(e.v0)] + folded[size_t(e.v1)]));
    return out;
}

std::vector<BezierNet> quadNets(const NavMesh& navmesh, const FoldedNetPoints& net) {
    return quadNets(navmesh, net, interiorEdgeOfQuadSides(navmesh.quadMesh()));
}

}  // namespace foldvr
