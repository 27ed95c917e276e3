// The Path tool's command (navmesh_edit.h addPath): a strip of quads along a drawn polyline, joined to the mesh at
// its ends.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <sstream>

#include <glm/geometric.hpp>

#include "foldvr/core/navmesh/navmesh_autogen.h"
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
// Four splits make 32 quads across: far finer than any room's turns need (pathSplitsForRoom).
constexpr int kMaxSplits = 4;

using edit_detail::findOrAddVertex;
using edit_detail::top;

// A joint a strip's end may be narrower or wider than the strip by this factor: more would squeeze or stretch its
// first quads by half or more.
constexpr double kJointWidthFactor = 1.5;

// Where a path end joins the mesh: a straight run of boundary vertices in boundary order, the middle one nearest the
// end, and the direction out of the mesh across them.
struct Joint {
    std::vector<int> chain;
    glm::dvec2 outward{0.0};
    int middle() const { return chain[chain.size() / 2]; }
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

// Walks along a mesh's boundary (its directed boundary edges, boundaryEdges), from one vertex to the next; built once
// per mesh, read for every candidate end.
class BoundaryWalk {
public:
    explicit BoundaryWalk(const std::vector<std::array<int, 3>>& boundary) {
        for (const auto& e : boundary) next_[e[0]] = e[1], previous_[e[1]] = e[0], ++out_[e[0]], ++in_[e[1]];
    }
    // The boundary vertices `half` edges before and after `middle` along the boundary, in order; empty where one of
    // them is a pinch or a corner of several boundaries (not exactly one boundary edge in and one out).
    std::vector<int> chain(int middle, int half) const {
        if (!simple(middle)) return {};
        std::vector<int> chain{middle};
        for (int k = 0; k < half; ++k) {
            const int before = previous_.at(chain.front()), after = next_.at(chain.back());
            if (!simple(before) || !simple(after) || before == after) return {};
            chain.insert(chain.begin(), before);
            chain.push_back(after);
        }
        return chain;
    }

private:
    bool simple(int v) const {
        const auto o = out_.find(v), i = in_.find(v);
        return o != out_.end() && o->second == 1 && i != in_.end() && i->second == 1;
    }
    std::map<int, int> next_, previous_, out_, in_;
};

// The joint of `lanes` boundary edges nearest to `end` (within `width`), nearly straight at every vertex and about
// `width` across (kJointWidthFactor), if any.
std::optional<Joint> jointNear(const RawPolygonMesh& mesh, const std::vector<std::array<int, 3>>& boundary,
                               const BoundaryWalk& walk, glm::dvec2 end, double width, int lanes) {
    std::optional<Joint> best;
    double bestDistance = width;
    for (const auto& in : boundary) {
        const int v = in[1];
        const double distance = glm::length(top(mesh.vertices[size_t(v)]) - end);
        if (distance > bestDistance) continue;
        const std::vector<int> chain = walk.chain(v, lanes / 2);
        if (chain.empty()) continue;
        bool straight = true;
        for (size_t i = 1; i + 1 < chain.size(); ++i) {
            const glm::dvec2 p = top(mesh.vertices[size_t(chain[i - 1])]), m = top(mesh.vertices[size_t(chain[i])]),
                             n = top(mesh.vertices[size_t(chain[i + 1])]);
            straight &= glm::dot(glm::normalize(p - m), glm::normalize(n - m)) <= std::cos(kStraightEndDegrees * M_PI / 180.0);
        }
        const glm::dvec2 p = top(mesh.vertices[size_t(chain.front())]), n = top(mesh.vertices[size_t(chain.back())]);
        const double across = glm::length(n - p);
        if (!straight || across > kJointWidthFactor * width || across * kJointWidthFactor < width) continue;
        // Out of the mesh: across the chain, away from the face the edge into the middle belongs to.
        glm::dvec2 centroid(0.0);
        for (const int c : mesh.faces[size_t(in[2])]) centroid += top(mesh.vertices[size_t(c)]);
        centroid /= double(mesh.faces[size_t(in[2])].size());
        glm::dvec2 normal = glm::normalize(glm::dvec2(-(n - p).y, (n - p).x));
        if (glm::dot(normal, centroid - top(mesh.vertices[size_t(v)])) > 0.0) normal = -normal;
        best = Joint{chain, normal};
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
    AddPath(std::vector<glm::dvec2> polyline, double width, double quadLength, int splits)
        : polyline_(std::move(polyline)), width_(width), quadLength_(quadLength), splits_(splits) {}
    std::string name() const override { return "Add path"; }

    void apply(RawPolygonMesh& mesh, double floorHeight) const override {
        if (!(width_ >= 0.3 && width_ <= 10.0)) throw EditError("a path must be 0.3 to 10 m wide");
        if (!(quadLength_ > 0.0 && quadLength_ <= 0.5 * width_ + 1e-9))
            throw EditError("a path's quads must be at most half its width long");
        if (!(splits_ >= 0 && splits_ <= kMaxSplits)) throw EditError("a path's quads may be split in four at most 4 times");
        const int lanes = 2 << splits_;
        std::vector<glm::dvec2> line;
        for (const glm::dvec2& p : polyline_)
            if (line.empty() || glm::length(p - line.back()) > 1e-6) line.push_back(p);
        if (line.size() < 2) throw EditError("a path needs two distinct points");
        // Ends that join the mesh start on its boundary, straight out of it for a quad.
        const std::vector<std::array<int, 3>> boundary = boundaryEdges(mesh);
        const BoundaryWalk walk(boundary);
        std::array<std::optional<Joint>, 2> joints{jointNear(mesh, boundary, walk, line.front(), width_, lanes),
                                                   jointNear(mesh, boundary, walk, line.back(), width_, lanes)};
        if (joints[0] && joints[1] && joints[0]->middle() == joints[1]->middle()) joints[1].reset();
        for (const int end : {0, 1}) {
            if (!joints[size_t(end)]) continue;
            const Joint& j = *joints[size_t(end)];
            const glm::dvec2 m = top(mesh.vertices[size_t(j.middle())]), out = m + quadLength_ * j.outward;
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
        // Split for the room as a generated network is (pathSplitsForRoom); the splits keep the strip's ends straight.
        for (int k = 0; k < splits_; ++k) strip = quadsSplitInFour(strip);
        // A joined end: the strip's end cross-section (its boundary chain around the end's middle) onto the joint's
        // vertices, in the order that keeps each near its own.
        const BoundaryWalk stripWalk(boundaryEdges(strip));
        for (const int end : {0, 1}) {
            if (!joints[size_t(end)]) continue;
            const Joint& j = *joints[size_t(end)];
            std::vector<int> section = stripWalk.chain(nearestVertex(strip, top(mesh.vertices[size_t(j.middle())])), lanes / 2);
            if (section.size() != j.chain.size()) throw EditError("the path's end could not be joined to the mesh's boundary");
            const auto at = [&](const RawPolygonMesh& m, int v) { return top(m.vertices[size_t(v)]); };
            const double kept = glm::length(at(strip, section.front()) - at(mesh, j.chain.front())) +
                                glm::length(at(strip, section.back()) - at(mesh, j.chain.back()));
            const double reversed = glm::length(at(strip, section.front()) - at(mesh, j.chain.back())) +
                                    glm::length(at(strip, section.back()) - at(mesh, j.chain.front()));
            if (reversed < kept) std::reverse(section.begin(), section.end());
            for (size_t i = 0; i < section.size(); ++i) strip.vertices[size_t(section[i])] = mesh.vertices[size_t(j.chain[i])];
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
    int splits_;
};

}  // namespace

std::unique_ptr<EditCommand> addPath(std::vector<glm::dvec2> polyline, double width, double quadLength, int splits) {
    return std::make_unique<AddPath>(std::move(polyline), width, quadLength, splits);
}

}  // namespace foldvr
