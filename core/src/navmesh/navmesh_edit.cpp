// Navigation-mesh edit commands, snapping, the snapshot history and the editable document (navmesh_edit.h).
#include "foldvr/core/navmesh/navmesh_edit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>

#include "navmesh_edit_internal.h"

namespace foldvr {
namespace {

using edit_detail::findOrAddVertex;
using edit_detail::top;

// Twice the signed area seen from +Y: positive for counter-clockwise (x right, z toward the viewer's bottom), the
// same sign convention as validateNavMesh.
double twiceSignedArea(const std::vector<glm::dvec2>& polygon) {
    double sum = 0.0;
    for (size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2 a = polygon[i] - polygon[0], b = polygon[(i + 1) % polygon.size()] - polygon[0];
        sum += a.y * b.x - a.x * b.y;
    }
    return sum;
}

std::string oneBased(int index) { return std::to_string(static_cast<long long>(index) + 1); }

void requireVertex(const RawPolygonMesh& mesh, int v) {
    if (v < 0 || size_t(v) >= mesh.vertices.size()) throw EditError("there is no vertex " + oneBased(v));
}

void requireFace(const RawPolygonMesh& mesh, int f) {
    if (f < 0 || size_t(f) >= mesh.faces.size()) throw EditError("there is no face " + oneBased(f));
}

void appendQuad(RawPolygonMesh& mesh, std::array<glm::dvec2, 4> corners, double floorHeight) {
    const std::vector<glm::dvec2> polygon(corners.begin(), corners.end());
    const double area2 = twiceSignedArea(polygon);
    if (!(std::abs(area2) > 2e-8)) throw EditError("a quad needs four corners enclosing an area");
    if (area2 < 0) std::reverse(corners.begin(), corners.end());
    // Work on a copy so a failure (a repeated corner) leaves the mesh untouched.
    RawPolygonMesh edited = mesh;
    std::vector<int> face;
    for (const glm::dvec2& c : corners) face.push_back(findOrAddVertex(edited, c, floorHeight));
    if (std::set<int>(face.begin(), face.end()).size() != 4) throw EditError("two corners of the quad coincide");
    edited.faces.push_back(face);
    mesh = std::move(edited);
}

// Faces traversing the directed edge a -> b.
std::vector<int> facesWithDirectedEdge(const RawPolygonMesh& mesh, int a, int b) {
    std::vector<int> result;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        for (size_t i = 0; i < face.size(); ++i)
            if (face[i] == a && face[(i + 1) % face.size()] == b) result.push_back(int(f));
    }
    return result;
}

class AddQuad : public EditCommand {
public:
    explicit AddQuad(const std::array<glm::dvec2, 4>& corners) : corners_(corners) {}
    std::string name() const override { return "Add quad"; }
    void apply(RawPolygonMesh& mesh, double floorHeight) const override { appendQuad(mesh, corners_, floorHeight); }

private:
    std::array<glm::dvec2, 4> corners_;
};

class AddRectangle : public EditCommand {
public:
    AddRectangle(glm::dvec2 c0, glm::dvec2 c1) : lo_(glm::min(c0, c1)), hi_(glm::max(c0, c1)) {}
    std::string name() const override { return "Add rectangle"; }
    void apply(RawPolygonMesh& mesh, double floorHeight) const override {
        appendQuad(mesh, {lo_, glm::dvec2(lo_.x, hi_.y), hi_, glm::dvec2(hi_.x, lo_.y)}, floorHeight);
    }

private:
    glm::dvec2 lo_, hi_;
};

class ExtrudeEdge : public EditCommand {
public:
    ExtrudeEdge(int v0, int v1, glm::dvec2 offset) : v0_(v0), v1_(v1), offset_(offset) {}
    std::string name() const override { return "Extrude edge"; }
    void apply(RawPolygonMesh& mesh, double floorHeight) const override {
        requireVertex(mesh, v0_);
        requireVertex(mesh, v1_);
        const std::vector<int> forward = facesWithDirectedEdge(mesh, v0_, v1_);
        const std::vector<int> backward = facesWithDirectedEdge(mesh, v1_, v0_);
        if (forward.size() + backward.size() != 1)
            throw EditError("the edge " + oneBased(v0_) + "-" + oneBased(v1_) + " is not a boundary edge");
        // The face runs a -> b counter-clockwise, so the new quad runs b -> a and then out along the offset.
        const int a = forward.empty() ? v1_ : v0_, b = forward.empty() ? v0_ : v1_;
        const glm::dvec2 pa = top(mesh.vertices[size_t(a)]), pb = top(mesh.vertices[size_t(b)]);
        const std::array<glm::dvec2, 4> corners{pb, pa, pa + offset_, pb + offset_};
        if (!(twiceSignedArea({corners.begin(), corners.end()}) > 2e-8))
            throw EditError("the extrusion must point away from the face");
        appendQuad(mesh, corners, floorHeight);
    }

private:
    int v0_, v1_;
    glm::dvec2 offset_;
};

class MoveVertices : public EditCommand {
public:
    MoveVertices(std::vector<int> vertices, glm::dvec2 delta) : vertices_(std::move(vertices)), delta_(delta) {}
    std::string name() const override { return "Move vertices"; }
    void apply(RawPolygonMesh& mesh, double) const override {
        for (int v : vertices_) requireVertex(mesh, v);
        // A set: a vertex listed twice still moves once.
        for (int v : std::set<int>(vertices_.begin(), vertices_.end())) {
            mesh.vertices[size_t(v)].x += delta_.x;
            mesh.vertices[size_t(v)].z += delta_.y;
        }
    }

private:
    std::vector<int> vertices_;
    glm::dvec2 delta_;
};

class TransformVertices : public EditCommand {
public:
    TransformVertices(std::vector<int> vertices, glm::dvec2 centre, glm::dmat2 linear, std::string name)
        : vertices_(std::move(vertices)), centre_(centre), linear_(linear), name_(std::move(name)) {}
    std::string name() const override { return name_; }
    void apply(RawPolygonMesh& mesh, double) const override {
        for (int v : vertices_) requireVertex(mesh, v);
        if (!std::isfinite(linear_[0][0]) || !std::isfinite(linear_[0][1]) || !std::isfinite(linear_[1][0]) ||
            !std::isfinite(linear_[1][1]) || !std::isfinite(centre_.x) || !std::isfinite(centre_.y))
            throw EditError("the transform is not finite");
        if (std::abs(linear_[0][0] * linear_[1][1] - linear_[0][1] * linear_[1][0]) < 1e-9)
            throw EditError("the transform would collapse the selection (scale 0)");
        for (int v : std::set<int>(vertices_.begin(), vertices_.end())) {
            glm::dvec3& p = mesh.vertices[size_t(v)];
            const glm::dvec2 q = centre_ + linear_ * (glm::dvec2(p.x, p.z) - centre_);
            p.x = q.x;
            p.z = q.y;
        }
    }

private:
    std::vector<int> vertices_;
    glm::dvec2 centre_;
    glm::dmat2 linear_;
    std::string name_;
};

// Removes the vertices in `drop` and renumbers the faces; the others keep their order.
void removeVertices(RawPolygonMesh& mesh, const std::set<int>& drop) {
    if (drop.empty()) return;
    std::vector<int> newIndex(mesh.vertices.size(), -1);
    std::vector<glm::dvec3> kept;
    for (size_t v = 0; v < mesh.vertices.size(); ++v)
        if (!drop.count(int(v))) {
            newIndex[v] = int(kept.size());
            kept.push_back(mesh.vertices[v]);
        }
    mesh.vertices = std::move(kept);
    for (std::vector<int>& face : mesh.faces)
        for (int& v : face) v = newIndex[size_t(v)];
}

class DeleteFaces : public EditCommand {
public:
    explicit DeleteFaces(std::vector<int> faces) : faces_(faces.begin(), faces.end()) {}
    std::string name() const override { return faces_.size() == 1 ? "Delete face" : "Delete faces"; }
    void apply(RawPolygonMesh& mesh, double) const override {
        for (int f : faces_) requireFace(mesh, f);
        if (faces_.empty()) throw EditError("no face to delete");
        std::set<int> candidates;  // vertices of deleted faces; only those may go (isolated ones stay as they were)
        std::vector<std::vector<int>> kept;
        for (size_t f = 0; f < mesh.faces.size(); ++f) {
            if (faces_.count(int(f)))
                candidates.insert(mesh.faces[f].begin(), mesh.faces[f].end());
            else
                kept.push_back(mesh.faces[f]);
        }
        for (const std::vector<int>& face : kept)
            for (int v : face) candidates.erase(v);
        mesh.faces = std::move(kept);
        removeVertices(mesh, candidates);
    }

private:
    std::set<int> faces_;
};

class SplitQuad : public EditCommand {
public:
    SplitQuad(int face, int edge) : face_(face), edge_(edge) {}
    std::string name() const override { return "Split quad"; }
    void apply(RawPolygonMesh& mesh, double) const override {
        requireFace(mesh, face_);
        if (edge_ < 0 || edge_ > 3) throw EditError("a quad's edge is numbered 0 to 3");
        if (mesh.faces[size_t(face_)].size() != 4) throw EditError("face " + oneBased(face_) + " is not a quad");
        RawPolygonMesh edited = mesh;
        // Which faces to cut, each with the index of its first cut edge: walk the strip both ways from face_.
        std::map<int, int> cuts{{face_, edge_}};
        for (int side : {0, 2}) {
            int f = face_, e = (edge_ + side) % 4;
            while (true) {
                const std::vector<int>& face = mesh.faces[size_t(f)];
                const int a = face[size_t(e)], b = face[size_t((e + 1) % 4)];
                const std::vector<int> across = facesWithDirectedEdge(mesh, b, a);
                if (across.size() != 1) break;  // boundary (or a broken mesh): the strip ends here
                const int g = across[0];
                const std::vector<int>& next = mesh.faces[size_t(g)];
                if (next.size() != 4 || cuts.count(g)) break;  // a non-quad ends it; a known face closes a ring
                const int j = int(std::find(next.begin(), next.end(), b) - next.begin());  // next runs b -> a
                cuts[g] = j;
                f = g;
                e = (j + 2) % 4;  // leave g through the opposite edge
            }
        }
        // One midpoint vertex per cut edge, shared by the two faces on it (found by its unordered end points).
        std::map<std::pair<int, int>, int> midpoints;
        const auto midpoint = [&](int a, int b) {
            const std::pair<int, int> key(std::min(a, b), std::max(a, b));
            auto it = midpoints.find(key);
            if (it != midpoints.end()) return it->second;
            const glm::dvec2 m = (top(edited.vertices[size_t(a)]) + top(edited.vertices[size_t(b)])) * 0.5;
            const double y = (edited.vertices[size_t(a)].y + edited.vertices[size_t(b)].y) * 0.5;  // on the edge
            edited.vertices.emplace_back(m.x, y, m.y);
            return midpoints[key] = int(edited.vertices.size() - 1);
        };
        // Cut in face order so the vertex and face numbering do not depend on where the user clicked along the strip.
        for (const auto& [f, e] : cuts) {
            const std::vector<int> q = mesh.faces[size_t(f)];
            const int c0 = q[size_t(e)], c1 = q[size_t((e + 1) % 4)], c2 = q[size_t((e + 2) % 4)], c3 = q[size_t((e + 3) % 4)];
            const int m01 = midpoint(c0, c1), m23 = midpoint(c2, c3);
            edited.faces[size_t(f)] = {c0, m01, m23, c3};
            edited.faces.push_back({m01, c1, c2, m23});
        }
        mesh = std::move(edited);
    }

private:
    int face_, edge_;
};

class WeldVertices : public EditCommand {
public:
    WeldVertices(int keep, int remove) : keep_(keep), remove_(remove) {}
    std::string name() const override { return "Weld vertices"; }
    void apply(RawPolygonMesh& mesh, double) const override {
        requireVertex(mesh, keep_);
        requireVertex(mesh, remove_);
        if (keep_ == remove_) throw EditError("cannot weld a vertex to itself");
        for (size_t f = 0; f < mesh.faces.size(); ++f) {
            const std::vector<int>& face = mesh.faces[f];
            if (std::count(face.begin(), face.end(), keep_) && std::count(face.begin(), face.end(), remove_))
                throw EditError("welding vertices " + oneBased(keep_) + " and " + oneBased(remove_) +
                                " would collapse face " + oneBased(int(f)));
        }
        for (std::vector<int>& face : mesh.faces)
            for (int& v : face)
                if (v == remove_) v = keep_;
        removeVertices(mesh, {remove_});
    }

private:
    int keep_, remove_;
};

// The whole mesh replaced (auto-generation): undoable like any edit, the previous mesh being the snapshot.
class ReplaceMesh : public EditCommand {
public:
    ReplaceMesh(RawPolygonMesh mesh, std::string name) : mesh_(std::move(mesh)), name_(std::move(name)) {}
    std::string name() const override { return name_; }
    void apply(RawPolygonMesh& mesh, double) const override { mesh = mesh_; }

private:
    RawPolygonMesh mesh_;
    std::string name_;
};

}  // namespace

std::unique_ptr<EditCommand> addQuad(const std::array<glm::dvec2, 4>& corners) { return std::make_unique<AddQuad>(corners); }
std::unique_ptr<EditCommand> addRectangle(glm::dvec2 c0, glm::dvec2 c1) { return std::make_unique<AddRectangle>(c0, c1); }
std::unique_ptr<EditCommand> extrudeEdge(int v0, int v1, glm::dvec2 offset) {
    return std::make_unique<ExtrudeEdge>(v0, v1, offset);
}
std::unique_ptr<EditCommand> rotateVertices(std::vector<int> vertices, glm::dvec2 centre, double radians) {
    const double c = std::cos(radians), s = std::sin(radians);
    // Counter-clockwise seen from +Y: +X turns toward -Z. glm is column-major: columns are the images of x and z.
    return std::make_unique<TransformVertices>(std::move(vertices), centre, glm::dmat2(c, -s, s, c), "Rotate vertices");
}

std::unique_ptr<EditCommand> scaleVertices(std::vector<int> vertices, glm::dvec2 centre, double factor) {
    return std::make_unique<TransformVertices>(std::move(vertices), centre, glm::dmat2(factor, 0.0, 0.0, factor),
                                               "Scale vertices");
}

std::unique_ptr<EditCommand> moveVertices(std::vector<int> vertices, glm::dvec2 delta) {
    return std::make_unique<MoveVertices>(std::move(vertices), delta);
}
std::unique_ptr<EditCommand> deleteFaces(std::vector<int> faces) { return std::make_unique<DeleteFaces>(std::move(faces)); }
std::unique_ptr<EditCommand> splitQuad(int face, int edge) { return std::make_unique<SplitQuad>(face, edge); }
std::unique_ptr<EditCommand> weldVertices(int keep, int remove) { return std::make_unique<WeldVertices>(keep, remove); }
std::unique_ptr<EditCommand> replaceMesh(RawPolygonMesh mesh, std::string name) {
    return std::make_unique<ReplaceMesh>(std::move(mesh), std::move(name));
}

SnapResult snapPoint(const RawPolygonMesh& mesh, glm::dvec2 p, const SnapSettings& settings, const std::vector<int>& ignore) {
    if (settings.toVertices && settings.vertexRadius > 0) {
        int best = -1;
        double bestDistance = settings.vertexRadius;
        for (size_t v = 0; v < mesh.vertices.size(); ++v) {
            const double d = glm::length(top(mesh.vertices[v]) - p);
            if (d <= bestDistance && std::find(ignore.begin(), ignore.end(), int(v)) == ignore.end()) {
                best = int(v);
                bestDistance = d;
            }
        }
        if (best >= 0) return {top(mesh.vertices[size_t(best)]), best};
    }
    if (settings.toGrid && settings.gridSize > 0)
        return {glm::dvec2(std::round(p.x / settings.gridSize), std::round(p.y / settings.gridSize)) * settings.gridSize, -1};
    return {p, -1};
}

void EditHistory::execute(std::unique_ptr<EditCommand> command, RawPolygonMesh& mesh, double floorHeight) {
    RawPolygonMesh before = mesh;
    command->apply(mesh, floorHeight);  // throws with the mesh unchanged (every command edits a copy or checks first)
    undo_.push_back({std::move(command), std::move(before)});
    redo_.clear();
    if (undo_.size() > maxSteps_) undo_.erase(undo_.begin());
}

bool EditHistory::undo(RawPolygonMesh& mesh) {
    if (undo_.empty()) return false;
    Step step = std::move(undo_.back());
    undo_.pop_back();
    std::swap(mesh, step.before);
    step.before = RawPolygonMesh{};  // redo re-runs the command on the restored mesh, so no second copy is kept
    redo_.push_back(std::move(step));
    return true;
}

bool EditHistory::redo(RawPolygonMesh& mesh, double floorHeight) {
    if (redo_.empty()) return false;
    Step step = std::move(redo_.back());
    redo_.pop_back();
    step.before = mesh;
    step.command->apply(mesh, floorHeight);
    undo_.push_back(std::move(step));
    return true;
}

NavMeshDocument::NavMeshDocument(RawPolygonMesh mesh, std::string path) : mesh_(std::move(mesh)), path_(std::move(path)) {
    double sum = 0.0;
    for (const glm::dvec3& v : mesh_.vertices) sum += v.y;
    floorHeight_ = mesh_.vertices.empty() ? 0.0 : sum / double(mesh_.vertices.size());
    report_ = validateNavMesh(mesh_);
}

NavMeshDocument NavMeshDocument::load(const std::string& objPath) { return NavMeshDocument(readObj(objPath), objPath); }

void NavMeshDocument::changed(long long revision) {
    revision_ = revision;
    report_ = validateNavMesh(mesh_);
}

void NavMeshDocument::execute(std::unique_ptr<EditCommand> command) {
    history_.execute(std::move(command), mesh_, floorHeight_);
    undoRevisions_.push_back(revision_);
    // The history drops its oldest steps past its limit; the revisions follow.
    while (undoRevisions_.size() > history_.undoCount()) undoRevisions_.erase(undoRevisions_.begin());
    redoRevisions_.clear();
    changed(nextRevision_++);
}

bool NavMeshDocument::undo() {
    if (!history_.undo(mesh_)) return false;
    redoRevisions_.push_back(revision_);
    const long long back = undoRevisions_.back();
    undoRevisions_.pop_back();
    changed(back);
    return true;
}

bool NavMeshDocument::redo() {
    if (!history_.redo(mesh_, floorHeight_)) return false;
    undoRevisions_.push_back(revision_);
    const long long forward = redoRevisions_.back();
    redoRevisions_.pop_back();
    changed(forward);
    return true;
}

void NavMeshDocument::save(const std::string& path) {
    const std::string target = path.empty() ? path_ : path;
    if (target.empty()) throw EditError("the navigation mesh has no file yet: save it under a name");
    writeObj(target, mesh_);
    path_ = target;
    savedRevision_ = revision_;
}

}  // namespace foldvr
