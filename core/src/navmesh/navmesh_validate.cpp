// validateNavMesh: one rule per NavMeshProblem. Everything works on the raw indices (not OpenMesh), so meshes that
// OpenMesh would refuse still get a precise report; orientation, convexity and overlap use CGAL's exact predicates.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <CGAL/box_intersection_d.h>
#include <glm/geometric.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "navmesh_topology.h"

namespace foldvr {
namespace {

using navmesh_detail::Point2;
using navmesh_detail::topViewPoint;

// A 10-million-face garbage file must not produce a giant report: past this many issues of one kind, one summary
// issue counts the rest.
constexpr int maxIssuesPerProblem = 100;

// A million kilometres: beyond any scene, and far enough below the double range that areas, centroids and
// distances computed downstream cannot overflow.
constexpr double maxCoordinate = 1e9;

bool usable(double x) { return std::abs(x) <= maxCoordinate; }  // false for NaN and infinities too

std::string number(double value) {
    std::ostringstream s;
    s << value;
    return s.str();
}

std::string oneBased(int index) { return std::to_string(static_cast<long long>(index) + 1); }

// Issues sorted into one list per problem so the report reads in rule order and each kind is capped on its own.
class IssueCollector {
public:
    void add(NavMeshProblem problem, std::string message, int face = -1, int otherFace = -1, int vertex = -1) {
        Bucket& bucket = buckets_[static_cast<size_t>(problem)];
        if (bucket.issues.size() < maxIssuesPerProblem)
            bucket.issues.push_back({problem, face, otherFace, vertex, std::move(message)});
        else
            ++bucket.suppressed;
    }

    NavMeshReport report() && {
        NavMeshReport report;
        for (size_t p = 0; p < buckets_.size(); ++p) {
            Bucket& bucket = buckets_[p];
            for (NavMeshIssue& issue : bucket.issues) report.issues.push_back(std::move(issue));
            if (bucket.suppressed > 0)
                report.issues.push_back({static_cast<NavMeshProblem>(p), -1, -1, -1,
                                         std::to_string(bucket.suppressed) + " more issues of kind '" +
                                             toString(static_cast<NavMeshProblem>(p)) + "' not listed"});
        }
        return report;
    }

private:
    struct Bucket {
        std::vector<NavMeshIssue> issues;
        std::int64_t suppressed = 0;
    };
    std::array<Bucket, static_cast<size_t>(NavMeshProblem::Overlap) + 1> buckets_;
};

struct UnionFind {
    explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), size_t{0}); }
    size_t find(size_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];  // path halving
        return x;
    }
    void unite(size_t a, size_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the smallest index stays the root
    }
    std::vector<size_t> parent;
};

// One use of an undirected edge by a face: the face's corners at the edge's lower and higher vertex.
struct EdgeUse {
    int low, high;  // vertex indices, low < high
    int face;
    bool forward;   // the face traverses low -> high
    size_t lowCorner, highCorner;
};

class Validator {
public:
    Validator(const RawPolygonMesh& mesh, const NavMeshLimits& limits) : mesh_(mesh), limits_(limits) {}

    NavMeshReport run() && {
        if (mesh_.faces.empty()) {
            issues_.add(NavMeshProblem::Empty, "the mesh has no faces");
            return std::move(issues_).report();
        }
        checkVertices();
        checkFaceIndices();
        checkFlatness();
        checkQuadShapes();
        checkEdges();
        checkOverlaps();
        return std::move(issues_).report();
    }

private:
    const std::vector<int>& face(size_t f) const { return mesh_.faces[f]; }
    glm::dvec2 top(int v) const { return {mesh_.vertices[v].x, mesh_.vertices[v].z}; }

    void checkVertices() {
        finite_.resize(mesh_.vertices.size());
        for (size_t v = 0; v < mesh_.vertices.size(); ++v) {
            const glm::dvec3& p = mesh_.vertices[v];
            finite_[v] = usable(p.x) && usable(p.y) && usable(p.z);
            if (!finite_[v])
                issues_.add(NavMeshProblem::NonFinite,
                            "vertex " + oneBased(int(v)) + " has a non-finite or absurdly large coordinate (" +
                                number(p.x) + ", " + number(p.y) + ", " + number(p.z) + ")",
                            -1, -1, int(v));
        }
    }

    // A face takes part in the topological rules when its indices are sound, in the geometric ones when its
    // vertices are also finite and it is a quad.
    void checkFaceIndices() {
        const size_t n = mesh_.faces.size();
        indicesOk_.assign(n, false);
        geometryOk_.assign(n, false);
        const int vertexCount = static_cast<int>(std::min<size_t>(mesh_.vertices.size(), INT32_MAX));
        for (size_t f = 0; f < n; ++f) {
            const std::vector<int>& vs = face(f);
            bool ok = true;
            for (size_t i = 0; i < vs.size() && ok; ++i) {
                if (vs[i] < 0 || vs[i] >= vertexCount) {
                    issues_.add(NavMeshProblem::BadIndex,
                                "face " + oneBased(int(f)) + " refers to vertex " + oneBased(vs[i]) + ", but there are " +
                                    std::to_string(vertexCount) + " vertices",
                                int(f), -1, vs[i]);
                    ok = false;
                }
                for (size_t j = 0; j < i && ok; ++j)
                    if (vs[j] == vs[i]) {
                        issues_.add(NavMeshProblem::BadIndex, "face " + oneBased(int(f)) + " repeats vertex " + oneBased(vs[i]),
                                    int(f), -1, vs[i]);
                        ok = false;
                    }
            }
            if (vs.size() != 4)
                issues_.add(NavMeshProblem::NotQuad,
                            "face " + oneBased(int(f)) + " has " + std::to_string(vs.size()) + " vertices, not 4", int(f));
            // Polygons of fewer than three vertices have no edges worth matching.
            indicesOk_[f] = ok && vs.size() >= 3;
            geometryOk_[f] = ok && vs.size() == 4 &&
                             std::all_of(vs.begin(), vs.end(), [&](int v) { return bool(finite_[v]); });
        }
    }

    void checkFlatness() {
        int lowest = -1, highest = -1;
        for (size_t v = 0; v < mesh_.vertices.size(); ++v) {
            if (!finite_[v]) continue;
            if (lowest < 0 || mesh_.vertices[v].y < mesh_.vertices[lowest].y) lowest = int(v);
            if (highest < 0 || mesh_.vertices[v].y > mesh_.vertices[highest].y) highest = int(v);
        }
        if (lowest < 0) return;
        const double low = mesh_.vertices[lowest].y, high = mesh_.vertices[highest].y;
        if (high - low > limits_.flatnessTolerance)
            issues_.add(NavMeshProblem::NotFlat,
                        "vertex heights range from " + number(low) + " m (vertex " + oneBased(lowest) + ") to " +
                            number(high) + " m (vertex " + oneBased(highest) + "), more than " +
                            number(limits_.flatnessTolerance) + " m apart",
                        -1, -1, highest);
    }

    // Degenerate, then convex, then orientation: each rule is only meaningful once the previous one holds.
    void checkQuadShapes() {
        const size_t n = mesh_.faces.size();
        convex_.assign(n, false);
        for (size_t f = 0; f < n; ++f) {
            if (!geometryOk_[f]) continue;
            const std::vector<int>& vs = face(f);
            const std::string name = "face " + oneBased(int(f));
            bool degenerate = false;
            for (int i = 0; i < 4 && !degenerate; ++i) {
                const int a = vs[i], b = vs[(i + 1) % 4];
                const double length = glm::length(top(b) - top(a));
                if (length < limits_.minEdgeLength) {
                    issues_.add(NavMeshProblem::Degenerate,
                                name + " is degenerate: edge " + oneBased(a) + "-" + oneBased(b) + " is " + number(length) +
                                    " m long in the top view",
                                int(f), -1, a);
                    degenerate = true;
                }
            }
            if (degenerate) continue;
            const double area = std::abs(navmesh_detail::twiceSignedArea({top(vs[0]), top(vs[1]), top(vs[2]), top(vs[3])})) / 2;
            if (!(area >= limits_.minArea)) {
                issues_.add(NavMeshProblem::Degenerate, name + " is degenerate: its area is " + number(area) + " m^2",
                            int(f));
                continue;
            }
            // Strictly convex: all four corners turn the same way. For a quad this also rules out self-crossing
            // (four same-sign turns of less than 180 degrees each add up to exactly one full turn).
            int left = 0, right = 0;
            for (int i = 0; i < 4; ++i) {
                const CGAL::Orientation o = CGAL::orientation(topViewPoint(top(vs[i])), topViewPoint(top(vs[(i + 1) % 4])),
                                                              topViewPoint(top(vs[(i + 2) % 4])));
                left += o == CGAL::LEFT_TURN;
                right += o == CGAL::RIGHT_TURN;
            }
            if (left != 4 && right != 4) {
                issues_.add(NavMeshProblem::NonConvex, name + " is not convex", int(f));
                continue;
            }
            convex_[f] = true;
            if (right == 4) issues_.add(NavMeshProblem::WrongOrientation, name + " is clockwise seen from +Y", int(f));
        }
    }

    // Edge map on the raw indices: manifold edges, consistent orientation, manifold vertices and connectivity.
    void checkEdges() {
        const size_t n = mesh_.faces.size();
        std::vector<size_t> firstCorner(n + 1, 0);
        for (size_t f = 0; f < n; ++f) firstCorner[f + 1] = firstCorner[f] + (indicesOk_[f] ? face(f).size() : 0);
        std::vector<EdgeUse> uses;
        uses.reserve(firstCorner[n]);
        for (size_t f = 0; f < n; ++f) {
            if (!indicesOk_[f]) continue;
            const std::vector<int>& vs = face(f);
            for (size_t i = 0; i < vs.size(); ++i) {
                const size_t j = (i + 1) % vs.size();
                const bool forward = vs[i] < vs[j];
                const size_t ci = firstCorner[f] + i, cj = firstCorner[f] + j;
                uses.push_back({std::min(vs[i], vs[j]), std::max(vs[i], vs[j]), int(f), forward, forward ? ci : cj,
                                forward ? cj : ci});
            }
        }
        std::sort(uses.begin(), uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
            return std::tie(a.low, a.high, a.face) < std::tie(b.low, b.high, b.face);
        });

        UnionFind pieces(n), fans(firstCorner[n]);
        for (size_t begin = 0; begin < uses.size();) {
            size_t end = begin + 1;
            while (end < uses.size() && uses[end].low == uses[begin].low && uses[end].high == uses[begin].high) ++end;
            const EdgeUse& first = uses[begin];
            const std::string edge = oneBased(first.low) + "-" + oneBased(first.high);
            if (end - begin > 2) {
                std::string faces;
                for (size_t k = begin; k < end && k < begin + 8; ++k) faces += (k > begin ? ", " : "") + oneBased(uses[k].face);
                if (end - begin > 8) faces += ", ...";
                issues_.add(NavMeshProblem::NonManifoldEdge,
                            "edge " + edge + " is shared by " + std::to_string(end - begin) + " faces (" + faces + ")",
                            first.face, uses[begin + 1].face, first.low);
            } else if (end - begin == 2 && uses[begin].forward == uses[begin + 1].forward) {
                issues_.add(NavMeshProblem::InconsistentOrientation,
                            "faces " + oneBased(first.face) + " and " + oneBased(uses[begin + 1].face) +
                                " traverse their shared edge " + edge + " in the same direction",
                            first.face, uses[begin + 1].face, first.low);
            }
            // Faces sharing an edge are in one piece, and their corners at each end of the edge are in one fan.
            for (size_t k = begin + 1; k < end; ++k) {
                pieces.unite(size_t(first.face), size_t(uses[k].face));
                fans.unite(first.lowCorner, uses[k].lowCorner);
                fans.unite(first.highCorner, uses[k].highCorner);
            }
            begin = end;
        }
        checkFans(firstCorner, fans);
        checkConnectivity(pieces);
    }

    // In a flat mesh without overlaps, several fans at a vertex can only be a pinch (cells touching diagonally),
    // which OpenMesh represents fine: the rule is then a matter of policy (NavMeshLimits::allowPinchVertices).
    void checkFans(const std::vector<size_t>& firstCorner, UnionFind& fans) {
        if (limits_.allowPinchVertices) return;
        std::vector<int> fanCount(mesh_.vertices.size(), 0);
        for (size_t f = 0; f < mesh_.faces.size(); ++f) {
            if (!indicesOk_[f]) continue;
            for (size_t i = 0; i < face(f).size(); ++i) {
                const size_t corner = firstCorner[f] + i;
                if (fans.find(corner) == corner) ++fanCount[face(f)[i]];
            }
        }
        for (size_t v = 0; v < fanCount.size(); ++v)
            if (fanCount[v] > 1)
                issues_.add(NavMeshProblem::NonManifoldVertex,
                            "the faces around vertex " + oneBased(int(v)) + " form " + std::to_string(fanCount[v]) +
                                " separate fans",
                            -1, -1, int(v));
    }

    void checkConnectivity(UnionFind& pieces) {
        int firstFace = -1;
        size_t pieceCount = 0;
        std::vector<int> otherPieces;  // the first face of each piece after the first
        for (size_t f = 0; f < mesh_.faces.size(); ++f) {
            if (!indicesOk_[f] || pieces.find(f) != f) continue;
            ++pieceCount;
            if (firstFace < 0)
                firstFace = int(f);
            else
                otherPieces.push_back(int(f));
        }
        for (int f : otherPieces)
            issues_.add(NavMeshProblem::Disconnected,
                        "the mesh has " + std::to_string(pieceCount) + " connected pieces: face " + oneBased(f) +
                            " is not connected to face " + oneBased(firstFace),
                        f, firstFace);
    }

    // Candidate pairs from CGAL's box intersection on top-view bounding boxes, then an exact separating-axis test.
    // Only convex quads take part: the test needs convexity, and other faces are reported already.
    void checkOverlaps() {
        using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, int>;
        std::vector<Box> boxes;
        std::vector<std::array<Point2, 4>> quads(mesh_.faces.size());
        for (size_t f = 0; f < mesh_.faces.size(); ++f) {
            if (!convex_[f]) continue;
            double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
            for (int i = 0; i < 4; ++i) {
                const glm::dvec2 p = top(face(f)[i]);
                quads[f][i] = topViewPoint(p);
                lo[0] = std::min(lo[0], p.x), lo[1] = std::min(lo[1], p.y);
                hi[0] = std::max(hi[0], p.x), hi[1] = std::max(hi[1], p.y);
            }
            // The separating-axis test below wants counter-clockwise quads; clockwise ones are reported already.
            if (CGAL::orientation(quads[f][0], quads[f][1], quads[f][2]) == CGAL::RIGHT_TURN)
                std::reverse(quads[f].begin(), quads[f].end());
            boxes.emplace_back(lo, hi, int(f));
        }
        // A garbage file (the same quad ten million times) would yield quadratically many pairs: the search stops
        // once the report is full, or once the candidates exceed what any sensible mesh needs (a grid cell's box
        // touches eight others), which leaves the mesh refused rather than accepted unchecked.
        struct StopSearch {};
        const std::int64_t candidateBudget = 64 * std::int64_t(boxes.size()) + 1000000;
        std::int64_t candidates = 0;
        std::vector<std::pair<int, int>> overlapping;
        bool stopped = false;
        try {
            CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
                if (++candidates > candidateBudget) throw StopSearch{};
                if (interiorsIntersect(quads[a.info()], quads[b.info()])) {
                    overlapping.emplace_back(std::min(a.info(), b.info()), std::max(a.info(), b.info()));
                    if (overlapping.size() > size_t(maxIssuesPerProblem)) throw StopSearch{};
                }
            });
        } catch (const StopSearch&) {
            stopped = true;
        }
        std::sort(overlapping.begin(), overlapping.end());  // the box search reports pairs in no useful order
        for (const auto& [f, g] : overlapping)
            issues_.add(NavMeshProblem::Overlap, "faces " + oneBased(f) + " and " + oneBased(g) + " overlap in the top view",
                        f, g);
        if (stopped)
            issues_.add(NavMeshProblem::Overlap, "the overlap check stopped early after " + std::to_string(candidates) +
                                                     " candidate face pairs; there may be more overlaps");
    }

    // Two convex polygons have disjoint interiors iff an edge line of one has every vertex of the other on its
    // closed outer side (the edges of their Minkowski difference are theirs). Touching along an edge or at a
    // vertex therefore does not count as overlap.
    static bool separatedByAnEdgeOf(const std::array<Point2, 4>& p, const std::array<Point2, 4>& q) {
        for (int i = 0; i < 4; ++i) {
            const bool allOutside = std::none_of(q.begin(), q.end(), [&](const Point2& v) {
                return CGAL::orientation(p[i], p[(i + 1) % 4], v) == CGAL::LEFT_TURN;
            });
            if (allOutside) return true;
        }
        return false;
    }
    static bool interiorsIntersect(const std::array<Point2, 4>& p, const std::array<Point2, 4>& q) {
        return !separatedByAnEdgeOf(p, q) && !separatedByAnEdgeOf(q, p);
    }

    const RawPolygonMesh& mesh_;
    const NavMeshLimits& limits_;
    IssueCollector issues_;
    std::vector<bool> finite_, indicesOk_, geometryOk_, convex_;
};

}  // namespace

NavMeshReport validateNavMesh(const RawPolygonMesh& mesh, const NavMeshLimits& limits) {
    return Validator(mesh, limits).run();
}

}  // namespace foldvr
