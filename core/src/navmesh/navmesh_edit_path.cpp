// The Path tool's command (navmesh_edit.h addPath): a strip of quads along a drawn polyline, joined to the mesh at
// its ends.
#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <utility>
#include <sstream>

#include <glm/geometric.hpp>

#include "foldvr/core/navmesh/navmesh_edit.h"
#include "navmesh_aligned_paths.h"
#include "navmesh_edit_internal.h"
#include "skeleton_graph.h"

namespace foldvr {
namespace {

// Two boundary edges meeting at least this straight (degrees) make one end a path can start on.
constexpr double kStraightEndDegrees = 150.0;
// Points of the polyline as the strip builder reads it: dense enough that its quarter-metre tangents follow the
// drawn segments.
constexpr double kPolylineStep = 0.05;

using edit_detail::findOrAddVertex;
using edit_detail::top;

// Where a path end joins the mesh: the boundary vertices (before, middle, after) along the boundary, and the
// direction out of the mesh across them.
struct Joint {
    int before = -1, middle = -1, after = -1;
    glm::dvec2 outward{0.0};
};

// The boundary edges: directed edges (a, b) of a face (the third value) whose reverse no face has.
std::vector<std::array<int, 3>> boundaryEdges(const RawPolygonMesh& mesh) {
    std::set<std::pair<int, int>> directed;
    for (const auto& face : mesh.faces)
        for (size_t i = 0; i < face.size(); ++i) directed.insert({face[i], face[(i + 1) % face.size()]});
    std::vector<std::array<int, 3>> boundary;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const auto& face = mesh.faces[f];
        for (size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            if (!directed.count({b, a})) boundary.push_back({a, b, int(f)});
        }
    }
    return boundary;
}

std::optional<Joint> jointNear(const RawPolygonMesh& mesh, const std::vector<std::array<int, 3>>& boundary, glm::dvec2 end,
                               double width) {
    std::optional<Joint> best;
    double bestDistance = width;
    for (const auto& in : boundary) {
        const int v = in[1];
        const double distance = glm::length(top(mesh.vertices[size_t(v)]) - end);
        if (distance > bestDistance) continue;
        std::vector<std::array<int, 3>> out;
        for (const auto& e : boundary)
            if (e[0] == v) out.push_back(e);
        size_t incoming = 0;
        for (const auto& e : boundary) incoming += e[1] == v;
        if (out.size() != 1 || incoming != 1) continue;  // a pinch or a corner of several boundaries
        const glm::dvec2 p = top(mesh.vertices[size_t(in[0])]), m = top(mesh.vertices[size_t(v)]),
                         n = top(mesh.vertices[size_t(out[0][1])]);
        const double cosine = glm::dot(glm::normalize(p - m), glm::normalize(n - m));
        if (cosine > std::cos(kStraightEndDegrees * M_PI / 180.0)) continue;
        // Out of the mesh: across p-n, away from the face the incoming edge belongs to.
        glm::dvec2 centroid(0.0);
        for (const int c : mesh.faces[size_t(in[2])]) centroid += top(mesh.vertices[size_t(c)]);
        centroid /= double(mesh.faces[size_t(in[2])].size());
        glm::dvec2 normal = glm::normalize(glm::dvec2(-(n - p).y, (n - p).x));
        if (glm::dot(normal, centroid - m) > 0.0) normal = -normal;
        best = Joint{in[0], v, out[0][1], normal};
        bestDistance = distance;
    }
    return best;
}

// The polyline with every corner rounded by a circular arc of `radius`, less where the segments beside it are too
// short (two corners share a segment's length, a corner next to an end has all of it), so that the strip's inner
// side does not fold over in a turn. Throws EditError where a turn gets a radius under half the width.
std::vector<glm::dvec2> rounded(const std::vector<glm::dvec2>& p, double radius, double width) {
    const size_t n = p.size();
    std::vector<double> turn(n, 0.0), tangent(n, 0.0);
    for (size_t i = 1; i + 1 < n; ++i) {
        const glm::dvec2 a = glm::normalize(p[i] - p[i - 1]), b = glm::normalize(p[i + 1] - p[i]);
        turn[i] = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
        tangent[i] = turn[i] < 1e-3 ? 0.0 : radius * std::tan(0.5 * turn[i]);
    }
    for (size_t i = 0; i + 1 < n; ++i) {
        const double length = glm::length(p[i + 1] - p[i]), used = tangent[i] + tangent[i + 1];
        if (used > length) {
            const double scale = length / used;
            tangent[i] *= scale;
            tangent[i + 1] *= scale;
        }
    }
    std::vector<glm::dvec2> out{p.front()};
    for (size_t i = 1; i + 1 < n; ++i) {
        if (tangent[i] <= 0.0) {
            out.push_back(p[i]);
            continue;
        }
        const glm::dvec2 a = glm::normalize(p[i] - p[i - 1]), b = glm::normalize(p[i + 1] - p[i]);
        const double r = tangent[i] / std::tan(0.5 * turn[i]);
        if (r < 0.55 * width) {
            std::ostringstream m;
            m << "the turn at (" << p[i].x << ", " << p[i].y << ") is too tight for a " << width
              << " m path: place the nodes beside it farther apart";
            throw EditError(m.str());
        }
        const glm::dvec2 start = p[i] - tangent[i] * a;
        const double side = a.x * b.y - a.y * b.x > 0.0 ? 1.0 : -1.0;
        const glm::dvec2 centre = start + side * r * glm::dvec2(-a.y, a.x);
        const int pieces = std::max(2, int(std::ceil(turn[i] * r / kPolylineStep)));
        for (int k = 0; k <= pieces; ++k) {
            const double angle = side * turn[i] * double(k) / pieces;
            const glm::dvec2 from = start - centre;
            out.push_back(centre + glm::dvec2(std::cos(angle) * from.x - std::sin(angle) * from.y,
                                              std::sin(angle) * from.x + std::cos(angle) * from.y));
        }
    }
    out.push_back(p.back());
    return out;
}

std::vector<glm::dvec2> densified(const std::vector<glm::dvec2>& p) {
    std::vector<glm::dvec2> out{p.front()};
    for (size_t i = 1; i < p.size(); ++i) {
        const int pieces = std::max(1, int(std::ceil(glm::length(p[i] - p[i - 1]) / kPolylineStep)));
        for (int k = 1; k <= pieces; ++k) out.push_back(glm::mix(p[i - 1], p[i], double(k) / pieces));
    }
    return out;
}

int nearestVertex(const RawPolygonMesh& mesh, glm::dvec2 p) {
    int best = -1;
    double bestDistance = 1e300;
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const double d = glm::length(top(mesh.vertices[v]) - p);
        if (d < bestDistance) bestDistance = d, best = int(v);
    }
    return best;
}

class AddPath : public EditCommand {
public:
    AddPath(std::vector<glm::dvec2> polyline, double width, double quadLength)
        : polyline_(std::move(polyline)), width_(width), quadLength_(quadLength) {}
    std::string name() const override { return "Add path"; }

    void apply(RawPolygonMesh& mesh, double floorHeight) const override {
        if (!(width_ >= 0.3 && width_ <= 10.0)) throw EditError("a path must be 0.3 to 10 m wide");
        if (!(quadLength_ > 0.0 && quadLength_ <= 0.5 * width_ + 1e-9))
            throw EditError("a path's quads must be at most half its width long");
        std::vector<glm::dvec2> line;
        for (const glm::dvec2& p : polyline_)
            if (line.empty() || glm::length(p - line.back()) > 1e-6) line.push_back(p);
        if (line.size() < 2) throw EditError("a path needs two distinct points");
        // Ends that join the mesh start on its boundary, straight out of it for a quad.
        const std::vector<std::array<int, 3>> boundary = boundaryEdges(mesh);
        std::array<std::optional<Joint>, 2> joints{jointNear(mesh, boundary, line.front(), width_),
                                                   jointNear(mesh, boundary, line.back(), width_)};
        if (joints[0] && joints[1] && joints[0]->middle == joints[1]->middle) joints[1].reset();
        for (const int end : {0, 1}) {
            if (!joints[size_t(end)]) continue;
            const Joint& j = *joints[size_t(end)];
            const glm::dvec2 m = top(mesh.vertices[size_t(j.middle)]), out = m + quadLength_ * j.outward;
            // Straight out for a quad, unless the next node already lies that way.
            const glm::dvec2 next = end == 0 ? line[1] : line[line.size() - 2];
            const bool straight = glm::dot(glm::normalize(next - m), j.outward) > std::cos(10.0 * M_PI / 180.0);
            if (end == 0) {
                line.front() = m;
                if (!straight && glm::length(line[1] - m) > quadLength_) line.insert(line.begin() + 1, out);
            } else {
                line.back() = m;
                if (!straight && glm::length(line[line.size() - 2] - m) > quadLength_) line.insert(line.end() - 1, out);
            }
        }
        SkeletonGraph graph;
        graph.nodes = {{line.front(), 0.5 * width_, 1}, {line.back(), 0.5 * width_, 1}};
        SkeletonGraph::Edge edge;
        edge.from = 0;
        edge.to = 1;
        // Turns at a radius of 0.6 widths: the inner side's quads keep a fifth of their length.
        edge.points = densified(rounded(line, 0.6 * width_, width_));
        // The strip builder narrows to the floor a quarter quad inside it: the floor here is the path itself.
        edge.halfWidth.assign(edge.points.size(), 0.5 * width_ + 0.25 * quadLength_);
        for (auto& n : graph.nodes) n.halfWidth = 0.5 * width_ + 0.25 * quadLength_;
        edge.step = kPolylineStep;
        graph.edges.push_back(std::move(edge));
        RawPolygonMesh strip;
        std::string problem;
        AlignedPathOptions drawn;
        drawn.skeletonEnds = false;
        if (!alignedPathQuads(graph, width_, quadLength_, floorHeight, strip, problem, drawn)) throw EditError(problem);
        // A joined end: the strip's end cross-section onto the boundary's three vertices (the nearer side to each).
        for (const int end : {0, 1}) {
            if (!joints[size_t(end)]) continue;
            const Joint& j = *joints[size_t(end)];
            const glm::dvec2 m = top(mesh.vertices[size_t(j.middle)]);
            const int centre = nearestVertex(strip, m);
            strip.vertices[size_t(centre)] = mesh.vertices[size_t(j.middle)];
            for (const int side : {j.before, j.after}) {
                const glm::dvec2 target = top(mesh.vertices[size_t(side)]);
                // The strip's end vertex on that side: the one nearest to it, half the width from the end.
                const int v = nearestVertex(strip, target);
                strip.vertices[size_t(v)] = mesh.vertices[size_t(side)];
            }
        }
        // The strip's vertices at a mesh vertex (the joined ends) are that vertex.
        RawPolygonMesh edited = mesh;
        std::vector<int> index(strip.vertices.size());
        for (size_t v = 0; v < strip.vertices.size(); ++v) index[v] = findOrAddVertex(edited, top(strip.vertices[v]), floorHeight);
        for (const auto& f : strip.faces) {
            std::vector<int> face;
            for (const int v : f) face.push_back(index[size_t(v)]);
            edited.faces.push_back(face);
        }
        const size_t before = validateNavMesh(mesh).issues.size();
        const NavMeshReport after = validateNavMesh(edited);
        if (after.issues.size() > before)
            throw EditError("the path cannot be added: " + after.summary() + " (draw it beside the quads, or from the end of a path)");
        mesh = std::move(edited);
    }

private:
    std::vector<glm::dvec2> polyline_;
    double width_, quadLength_;
};

}  // namespace

std::unique_ptr<EditCommand> addPath(std::vector<glm::dvec2> polyline, double width, double quadLength) {
    return std::make_unique<AddPath>(std::move(polyline), width, quadLength);
}

}  // namespace foldvr
