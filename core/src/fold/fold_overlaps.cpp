// Overlaps of M' in P and R* (fold_overlaps.h). Candidate pairs from CGAL's box intersection, triangle overlap
// areas from CGAL's exact-predicate kernel.
#include "foldvr/core/fold/fold_overlaps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <boost/variant/get.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/geodesic_quads.h"
#include "foldvr/runtime/quad_mesh.h"

namespace foldvr {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Triangle = Kernel::Triangle_2;
using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 2, const int*>;

constexpr double kMinOverlapArea = 1e-6;  // m^2: 1 mm^2, far above round-off along shared edges

double overlapArea(const Triangle& a, const Triangle& b) {
    if (!CGAL::do_intersect(a, b)) return 0.0;
    const auto result = CGAL::intersection(a, b);
    if (!result) return 0.0;
    if (const Triangle* t = boost::get<Triangle>(&*result)) return std::abs(t->area());
    if (const std::vector<Point>* polygon = boost::get<std::vector<Point>>(&*result))
        return std::abs(CGAL::polygon_area_2(polygon->begin(), polygon->end(), Kernel()));
    return 0.0;  // a point or a segment: touching only
}

}  // namespace

FoldOverlaps measureFoldOverlaps(const NavMesh& mesh, const std::vector<glm::dvec2>& folded, double radius) {
    const size_t n = mesh.faceCount();
    std::vector<int> ids(n);
    std::vector<std::array<Triangle, 2>> triangles(n);
    std::vector<Box> boxes;
    boxes.reserve(n);
    for (size_t f = 0; f < n; ++f) {
        ids[f] = int(f);
        const auto v = mesh.faceVertices(int(f));
        std::array<Point, 4> p;
        double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
        for (int k = 0; k < 4; ++k) {
            const glm::dvec2 x = folded[size_t(v[size_t(k)])];
            p[size_t(k)] = Point(x.x, x.y);
            lo[0] = std::min(lo[0], x.x), lo[1] = std::min(lo[1], x.y);
            hi[0] = std::max(hi[0], x.x), hi[1] = std::max(hi[1], x.y);
        }
        triangles[f] = {Triangle(p[0], p[1], p[2]), Triangle(p[0], p[2], p[3])};
        boxes.emplace_back(lo, hi, &ids[f]);
    }
    std::vector<std::vector<int>> partners(n);
    FoldOverlaps out;
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
        const int fa = *a.handle(), fb = *b.handle();
        const auto va = mesh.faceVertices(fa), vb = mesh.faceVertices(fb);
        for (const int x : va)
            if (std::find(vb.begin(), vb.end(), x) != vb.end()) return;  // neighbours in M touch by construction
        double area = 0.0;
        for (const Triangle& ta : triangles[size_t(fa)])
            for (const Triangle& tb : triangles[size_t(fb)]) area += overlapArea(ta, tb);
        if (area <= kMinOverlapArea) return;
        ++out.overlappingPairs;
        partners[size_t(std::min(fa, fb))].push_back(std::max(fa, fb));
    });
    for (size_t f = 0; f < n; ++f) {
        if (partners[f].empty()) continue;
        // As the draw radius is measured: centroid to centroid through shared edges.
        const QuadMesh& q = mesh.quadMesh();
        const std::vector<double> d = geodesicQuadDistances(q, int(f), q.centroid(int(f)), std::numeric_limits<double>::infinity());
        std::sort(partners[f].begin(), partners[f].end());
        for (const int g : partners[f]) {
            out.safeRadius = std::min(out.safeRadius, d[size_t(g)]);
            if (d[size_t(g)] < radius) {
                ++out.nearOverlaps;
                out.near.push_back({int(f), g});
            }
        }
    }
    return out;
}

}  // namespace foldvr
