// Quads that follow the paths (navmesh_aligned_paths.h).
#include "navmesh_aligned_paths.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

namespace foldvr {
namespace {

glm::dvec2 left(glm::dvec2 t) { return {-t.y, t.x}; }

// Arc length along a polyline, and the point and unit tangent at arc length s.
struct Polyline {
    std::vector<glm::dvec2> p;
    std::vector<double> along, halfWidth, squeeze;
    Polyline(std::vector<glm::dvec2> points, std::vector<double> widths, std::vector<double> squeezes = {})
        : p(std::move(points)), along{0.0}, halfWidth(std::move(widths)), squeeze(std::move(squeezes)) {
        for (size_t i = 1; i < p.size(); ++i) along.push_back(along.back() + glm::length(p[i] - p[i - 1]));
    }
    double halfWidthAt(double s) const {
        const size_t k = segmentAt(s);
        return std::min(halfWidth[k - 1], halfWidth[k]);
    }
    // SkeletonGraph::Edge::squeeze at s (1 where there is none).
    double squeezeAt(double s) const {
        if (squeeze.empty()) return 1.0;
        const size_t k = segmentAt(s);
        return std::min(squeeze[k - 1], squeeze[k]);
    }
    double length() const { return along.back(); }
    size_t segmentAt(double s) const {
        size_t k = 1;
        while (k + 1 < p.size() && along[k] < s) ++k;
        return k;
    }
    glm::dvec2 at(double s) const {
        const size_t k = segmentAt(s);
        const double span = along[k] - along[k - 1];
        return glm::mix(p[k - 1], p[k], span > 0.0 ? std::clamp((s - along[k - 1]) / span, 0.0, 1.0) : 0.0);
    }
    // Averaged over a quarter metre on each side, so a cross-section does not follow one segment's kink.
    glm::dvec2 tangent(double s) const {
        const glm::dvec2 d = at(std::min(length(), s + 0.25)) - at(std::max(0.0, s - 0.25));
        return glm::length(d) > 1e-12 ? glm::normalize(d) : glm::dvec2(1.0, 0.0);
    }
};

// One edge of the graph seen from one of its end nodes.
struct Arm {
    size_t edge;
    bool atFrom;        // the node is the edge's first point
    glm::dvec2 direction;
    double angle;
    // Filled by the fan: the arm's first cross-section (seen outward from the node) and how far along it starts.
    int right = -1, middle = -1, leftSide = -1;
    double start = 0.0;
};

double signedArea(const std::array<glm::dvec2, 4>& q) {
    double a = 0.0;
    for (size_t i = 0; i < 4; ++i) a += q[i].x * q[(i + 1) % 4].y - q[(i + 1) % 4].x * q[i].y;
    return 0.5 * a;
}

bool strictlyConvex(const std::array<glm::dvec2, 4>& q) {
    for (size_t i = 0; i < 4; ++i) {
        const glm::dvec2 a = q[(i + 1) % 4] - q[i], b = q[(i + 2) % 4] - q[(i + 1) % 4];
        if (a.x * b.y - a.y * b.x <= 1e-9) return false;  // counter-clockwise in (x, z)
    }
    return true;
}

// An edge's polyline with its last two widths before a dead end made straight, along the direction of the width
// before them: the thinning curls where it ends (the corners of a corridor's end wall pull it aside over about the
// floor's width), a visitor walks on straight.
Polyline straightEnds(const SkeletonGraph& graph, const SkeletonGraph::Edge& e, double width) {
    Polyline l(e.points, e.halfWidth, e.squeeze);
    if (l.length() < 4.0 * width) return l;
    std::vector<glm::dvec2> p = e.points;
    for (const bool atFrom : {true, false}) {
        if (graph.nodes[size_t(atFrom ? e.from : e.to)].degree != 1) continue;
        const double s0 = atFrom ? 2.0 * width : l.length() - 2.0 * width, s1 = atFrom ? 3.0 * width : l.length() - 3.0 * width;
        const glm::dvec2 base = l.at(s0), t = glm::normalize(base - l.at(s1));
        std::vector<glm::dvec2> straight = p;
        bool near = true;  // a path that really turns at its end keeps its turn
        for (size_t k = 0; k < p.size(); ++k) {
            const double beyond = atFrom ? s0 - l.along[k] : l.along[k] - s0;
            if (beyond <= 0.0) continue;
            straight[k] = base + beyond * t;
            near = near && glm::length(straight[k] - p[k]) <= 0.5 * e.halfWidth[k];
        }
        if (near) p = std::move(straight);
    }
    return Polyline(std::move(p), e.halfWidth, e.squeeze);
}

// The graph with every edge between two nodes that is shorter than `minLength` contracted into one node (two
// junctions that close have no room for a strip between their fans), and loops that short removed.
SkeletonGraph contracted(SkeletonGraph g, double minLength) {
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t e = 0; e < g.edges.size(); ++e) {
            const SkeletonGraph::Edge edge = g.edges[e];
            const double length = edge.step * double(edge.points.size() - 1);
            if (length >= minLength) continue;
            const int keep = edge.from, gone = edge.to;
            if (keep != gone && (g.nodes[size_t(keep)].degree == 1 || g.nodes[size_t(gone)].degree == 1)) continue;
            g.edges.erase(g.edges.begin() + long(e));
            if (keep != gone) {
                const glm::dvec2 merged = 0.5 * (g.nodes[size_t(keep)].position + g.nodes[size_t(gone)].position);
                g.nodes[size_t(keep)].position = merged;
                g.nodes[size_t(keep)].squeeze = std::min(g.nodes[size_t(keep)].squeeze, g.nodes[size_t(gone)].squeeze);
                g.nodes[size_t(keep)].degree += g.nodes[size_t(gone)].degree - 2;
                g.nodes[size_t(gone)].degree = 0;
                for (auto& other : g.edges) {
                    for (const bool atFrom : {true, false}) {
                        int& node = atFrom ? other.from : other.to;
                        if (node != gone && node != keep) continue;
                        node = keep;
                        // The edge now starts (or ends) at the merged node.
                        if (atFrom) other.points.front() = merged;
                        else other.points.back() = merged;
                    }
                }
            } else {
                g.nodes[size_t(keep)].degree -= 2;
            }
            changed = true;
            break;
        }
    }
    return g;
}

}  // namespace

double stripHalfWidth(double floorHalfWidth, double width, double quadLength) {
    return std::clamp(floorHalfWidth - 0.25 * quadLength, 0.25 * width, 0.5 * width);
}

bool floorNarrowsTheStrip(double floorHalfWidth, double width, double quadLength) {
    return floorHalfWidth - 0.25 * quadLength > 0.25 * width;
}

bool alignedPathQuads(const SkeletonGraph& skeleton, double width, double quadLength, double floorHeight,
                      RawPolygonMesh& mesh, std::string& problem, const AlignedPathOptions& options, glm::dvec2* where) {
    mesh = {};
    // A fan reaches about half the width into each of its edges: an edge needs that at both ends, and a quarter quad.
    const SkeletonGraph graph = contracted(skeleton, width + 0.25 * quadLength);
    const double half = 0.5 * width;
    std::vector<glm::dvec2> v2;
    const auto vertex = [&](glm::dvec2 p) {
        v2.push_back(p);
        return int(v2.size() - 1);
    };
    std::vector<std::array<int, 4>> quads;  // counter-clockwise in (x, z) while building
    std::vector<Polyline> lines;
    for (const auto& e : graph.edges) lines.push_back(options.skeletonEnds ? straightEnds(graph, e, width) : Polyline(e.points, e.halfWidth, e.squeeze));

    // The arms of every node, by angle.
    std::vector<std::vector<Arm>> arms(graph.nodes.size());
    for (size_t e = 0; e < graph.edges.size(); ++e) {
        const Polyline& l = lines[e];
        if (l.length() < 1e-6) continue;
        for (const bool atFrom : {true, false}) {
            const double s = std::min(width, 0.5 * l.length());
            const glm::dvec2 node = atFrom ? l.at(0.0) : l.at(l.length());
            glm::dvec2 d = (atFrom ? l.at(s) : l.at(l.length() - s)) - node;
            if (glm::length(d) < 1e-9) d = (atFrom ? l.p.back() : l.p.front()) - node;
            if (glm::length(d) < 1e-9) continue;  // a loop back to its own point: nothing to mesh
            d = glm::normalize(d);
            arms[size_t(atFrom ? graph.edges[e].from : graph.edges[e].to)].push_back({e, atFrom, d, std::atan2(d.y, d.x)});
        }
    }
    for (size_t n = 0; n < graph.nodes.size(); ++n) {
        auto& a = arms[n];
        std::sort(a.begin(), a.end(), [](const Arm& x, const Arm& y) { return x.angle < y.angle; });
        const glm::dvec2 c = graph.nodes[n].position;
        if (a.empty()) continue;  // merged into another node
        if (a.size() == 1) {
            // A dead end: the skeleton stops about the floor's half-width short of the end wall, so the strip goes
            // on past it by up to half the path's width (a quarter quad short of the wall), across its last tangent
            // and as narrow as the floor there.
            const Polyline& l = lines[a[0].edge];
            const glm::dvec2 t = a[0].atFrom ? l.tangent(0.0) : -l.tangent(l.length());
            const double floorHalf = l.halfWidthAt(a[0].atFrom ? 0.0 : l.length()) - 0.25 * quadLength;
            const double h = stripHalfWidth(l.halfWidthAt(a[0].atFrom ? 0.0 : l.length()), width, quadLength) *
                             l.squeezeAt(a[0].atFrom ? 0.0 : l.length());
            const double beyond = options.skeletonEnds ? std::clamp(floorHalf, 0.0, half) : 0.0;
            const glm::dvec2 end = c - beyond * t;
            a[0].middle = vertex(end);
            a[0].right = vertex(end - h * left(t));
            a[0].leftSide = vertex(end + h * left(t));
            continue;
        }
        // Between neighbouring arms i and i + 1 the vertex both strips' sides end at, on the bisector, half the
        // width from both (capped at twice the width where the arms are nearly parallel); narrower where the floor
        // around the node is.
        const double hs = stripHalfWidth(graph.nodes[n].halfWidth, width, quadLength) * graph.nodes[n].squeeze;
        std::vector<glm::dvec2> side(a.size());
        for (size_t i = 0; i < a.size(); ++i) {
            const Arm& next = a[(i + 1) % a.size()];
            double alpha = next.angle - a[i].angle;
            if (alpha <= 0.0) alpha += 2.0 * M_PI;
            const double bisector = a[i].angle + 0.5 * alpha;
            const double d = std::min(2.0 * width, hs / std::max(std::sin(0.5 * alpha), 1e-6));
            side[i] = c + d * glm::dvec2(std::cos(bisector), std::sin(bisector));
        }
        std::vector<int> sideIndex(a.size());
        for (size_t i = 0; i < a.size(); ++i) sideIndex[i] = vertex(side[i]);
        for (size_t i = 0; i < a.size(); ++i) {
            const glm::dvec2 before = side[(i + a.size() - 1) % a.size()], after = side[i];
            a[i].start = std::max({hs, glm::dot(before - c, a[i].direction), glm::dot(after - c, a[i].direction)});
            // Along the arm's direction, not its polyline: the fan's quads are convex whatever the path does next.
            a[i].middle = vertex(c + a[i].start * a[i].direction);
            a[i].leftSide = sideIndex[i];
            a[i].right = sideIndex[(i + a.size() - 1) % a.size()];
        }
        // The fan: one quad per pair of neighbouring arms, around the middle of the fan's outline (a point inside
        // it for the angles paths meet at, where the node itself may lie on a straight side).
        glm::dvec2 centre(0.0);
        for (size_t i = 0; i < a.size(); ++i) centre += v2[size_t(a[i].middle)] + side[i];
        const int hub = vertex(centre / double(2 * a.size()));
        for (size_t i = 0; i < a.size(); ++i) quads.push_back({hub, a[i].middle, sideIndex[i], a[(i + 1) % a.size()].middle});
    }

    // The strips: cross-sections (right, middle, left seen along the edge) about quadLength apart.
    for (size_t e = 0; e < graph.edges.size(); ++e) {
        const Polyline& l = lines[e];
        if (l.length() < 1e-6) continue;
        const auto find = [&](int node, bool atFrom) -> const Arm& {
            for (const Arm& arm : arms[size_t(node)])
                if (arm.edge == e && arm.atFrom == atFrom) return arm;
            return arms[size_t(node)].front();
        };
        const Arm& first = find(graph.edges[e].from, true);
        const Arm& last = find(graph.edges[e].to, false);
        const double s0 = first.start, s1 = l.length() - last.start;
        if (s1 - s0 < 0.25 * quadLength) {
            std::ostringstream m;
            m << "a path of " << l.length() << " m between two junctions is too short for their quads";
            problem = m.str();
            if (where) *where = l.at(0.5 * l.length());
            return false;
        }
        const int pieces = std::max(1, int(std::lround((s1 - s0) / quadLength)));
        std::vector<std::array<int, 3>> sections{{first.right, first.middle, first.leftSide}};
        for (int k = 1; k < pieces; ++k) {
            const double s = s0 + (s1 - s0) * k / pieces;
            const glm::dvec2 p = l.at(s), n = left(l.tangent(s));
            // Narrower where the floor is: the strip stays a quarter quad inside it.
            const double h = stripHalfWidth(l.halfWidthAt(s), width, quadLength) * l.squeezeAt(s);
            sections.push_back({vertex(p - h * n), vertex(p), vertex(p + h * n)});
        }
        // Seen outward from the far node the sides swap.
        sections.push_back({last.leftSide, last.middle, last.right});
        // A junction's cross-section is skewed (its sides end where the neighbouring arms' do), and a path may bend
        // more tightly than half its width for a moment: where the quads between the last cross-section kept and
        // the next would not be convex, the next one goes, and the quads reach to the one after it.
        const auto convexBetween = [&](const std::array<int, 3>& a, const std::array<int, 3>& b) {
            const auto corners = [&](int i0, int i1, int i2, int i3) {
                return std::array<glm::dvec2, 4>{v2[size_t(i0)], v2[size_t(i1)], v2[size_t(i2)], v2[size_t(i3)]};
            };
            return strictlyConvex(corners(a[0], b[0], b[1], a[1])) && strictlyConvex(corners(a[1], b[1], b[2], a[2]));
        };
        std::vector<std::array<int, 3>> kept{sections.front()};
        for (size_t k = 1; k + 1 < sections.size(); ++k)
            if (convexBetween(kept.back(), sections[k])) kept.push_back(sections[k]);
        kept.push_back(sections.back());
        while (kept.size() > 2 && !convexBetween(kept[kept.size() - 2], kept.back())) kept.erase(kept.end() - 2);
        for (size_t k = 1; k < kept.size(); ++k) {
            const auto& a = kept[k - 1];
            const auto& b = kept[k];
            quads.push_back({a[0], b[0], b[1], a[1]});
            quads.push_back({a[1], b[1], b[2], a[2]});
        }
    }
    for (const auto& q : quads) {
        const std::array<glm::dvec2, 4> corners{v2[size_t(q[0])], v2[size_t(q[1])], v2[size_t(q[2])], v2[size_t(q[3])]};
        if (!strictlyConvex(corners) || signedArea(corners) <= 1e-6) {
            std::ostringstream m;
            m << "a quad near (" << corners[0].x << ", " << corners[0].y << ") is not convex: paths meet there at angles "
              << "the strips cannot follow";
            problem = m.str();
            if (where) *where = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
            return false;
        }
    }
    // Only the vertices the quads use (a cross-section left out leaves its own), in order.
    std::vector<int> index(v2.size(), -1);
    for (const auto& q : quads)
        for (const int v : q) index[size_t(v)] = 0;
    for (size_t v = 0; v < v2.size(); ++v)
        if (index[v] == 0) {
            index[v] = int(mesh.vertices.size());
            mesh.vertices.push_back({v2[v].x, floorHeight, v2[v].y});
        }
    // Counter-clockwise seen from +Y is clockwise in (x, z): reversed.
    for (const auto& q : quads) mesh.faces.push_back({index[size_t(q[3])], index[size_t(q[2])], index[size_t(q[1])], index[size_t(q[0])]});
    return true;
}

}  // namespace foldvr
