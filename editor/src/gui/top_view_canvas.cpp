// The top view's canvas (top_view_canvas.h).
#include "gui/top_view_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "foldvr/runtime/errors.h"

namespace foldvr::gui {
namespace {

constexpr float kVertexPickPixels = 7.0f;
constexpr float kEdgePickPixels = 6.0f;

// Distance from p to the segment a-b.
float segmentDistance(ImVec2 p, ImVec2 a, ImVec2 b) {
    const glm::vec2 ab(b.x - a.x, b.y - a.y), ap(p.x - a.x, p.y - a.y);
    const float len2 = glm::dot(ab, ab);
    const float t = len2 > 0 ? std::clamp(glm::dot(ap, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(ap - ab * t);
}

std::int64_t edgeKey(int a, int b) { return (std::int64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b)); }

// How many faces use each undirected edge: 1 means a boundary edge.
std::unordered_map<std::int64_t, int> edgeUse(const RawPolygonMesh& mesh) {
    std::unordered_map<std::int64_t, int> use;
    for (const std::vector<int>& f : mesh.faces)
        for (size_t i = 0; i < f.size(); ++i) ++use[edgeKey(f[i], f[(i + 1) % f.size()])];
    return use;
}

}  // namespace

bool listHas(const std::vector<int>& list, int value) { return std::find(list.begin(), list.end(), value) != list.end(); }

void toggleIn(std::vector<int>& list, int value) {
    auto it = std::find(list.begin(), list.end(), value);
    if (it == list.end()) list.push_back(value); else list.erase(it);
}

bool keyPressed(ImGuiKey key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false); }

ImVec2 TopViewCanvas::toScreen(glm::dvec2 p) const {
    return ImVec2(float(canvasMin.x + canvasSize.x * 0.5 + (p.x - centre.x) * pixelsPerMetre),
                  float(canvasMin.y + canvasSize.y * 0.5 + (p.y - centre.y) * pixelsPerMetre));
}

glm::dvec2 TopViewCanvas::toWorld(ImVec2 s) const {
    return centre + glm::dvec2(s.x - canvasMin.x - canvasSize.x * 0.5, s.y - canvasMin.y - canvasSize.y * 0.5) / pixelsPerMetre;
}

glm::dvec2 TopViewCanvas::snapped(const NavMeshDocument& doc, glm::dvec2 p, const std::vector<int>& ignore) const {
    SnapSettings s = snap;
    s.vertexRadius = kVertexPickPixels * 1.5 / pixelsPerMetre;  // "near" is a screen distance
    if (ImGui::GetIO().KeyAlt) s.toGrid = s.toVertices = false;  // Alt: no snapping, as in most editors
    return snapPoint(doc.mesh(), p, s, ignore).point;
}

int TopViewCanvas::pickVertex(const NavMeshDocument& doc, ImVec2 mouse) const {
    int best = -1;
    float bestDistance = kVertexPickPixels;
    for (size_t v = 0; v < doc.mesh().vertices.size(); ++v) {
        const ImVec2 s = toScreen(doc.vertex(int(v)));
        const float d = std::hypot(s.x - mouse.x, s.y - mouse.y);
        if (d <= bestDistance) best = int(v), bestDistance = d;
    }
    return best;
}

int TopViewCanvas::pickFace(const NavMeshDocument& doc, glm::dvec2 p) const {
    const RawPolygonMesh& mesh = doc.mesh();
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        if (face.size() < 3) continue;
        // Inside a convex counter-clockwise polygon (seen from +Y): on the same side of every edge. Bad faces are
        // picked too, on a best-effort basis: the sign of the first edge decides.
        int positive = 0, negative = 0;
        for (size_t i = 0; i < face.size(); ++i) {
            if (face[i] < 0 || size_t(face[i]) >= mesh.vertices.size()) { positive = negative = 1; break; }
            const glm::dvec2 a = doc.vertex(face[i]), b = doc.vertex(face[(i + 1) % face.size()]);
            const double cross = (a.y - p.y) * (b.x - p.x) - (a.x - p.x) * (b.y - p.y);
            (cross >= 0 ? positive : negative)++;
        }
        if (positive == 0 || negative == 0) return int(f);
    }
    return -1;
}

TopViewCanvas::EdgePick TopViewCanvas::pickEdge(const NavMeshDocument& doc, ImVec2 mouse, bool boundaryOnly) const {
    const RawPolygonMesh& mesh = doc.mesh();
    const auto use = boundaryOnly ? edgeUse(mesh) : std::unordered_map<std::int64_t, int>{};
    EdgePick best;
    float bestDistance = kEdgePickPixels;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        for (size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            if (a < 0 || b < 0 || size_t(a) >= mesh.vertices.size() || size_t(b) >= mesh.vertices.size()) continue;
            if (boundaryOnly && use.at(edgeKey(a, b)) != 1) continue;
            const float d = segmentDistance(mouse, toScreen(doc.vertex(a)), toScreen(doc.vertex(b)));
            if (d < bestDistance) best = {int(f), int(i), a, b}, bestDistance = d;
        }
    }
    return best;
}

void TopViewCanvas::run(NavMeshDocument& doc, std::unique_ptr<EditCommand> command) {
    try {
        doc.execute(std::move(command));
    } catch (const EditError& e) {
        log_(std::string("edit refused: ") + e.what());
    }
    sanitiseSelection(doc);
}

void TopViewCanvas::sanitiseSelection(const NavMeshDocument& doc) {
    const int nv = int(doc.mesh().vertices.size()), nf = int(doc.mesh().faces.size());
    std::erase_if(selectedVertices, [&](int v) { return v >= nv; });
    std::erase_if(selectedFaces, [&](int f) { return f >= nf; });
}

void TopViewCanvas::flagOffFloor(const NavMeshDocument& doc, size_t firstNewFace) {
    if (!floorCheck_) return;
    try {
        offFloorFaces_ = floorCheck_(doc.mesh(), firstNewFace, doc.floorHeight());
    } catch (const Error& e) {
        log_(std::string("the floor under the path could not be checked: ") + e.what());
        return;
    }
    offFloorRevision_ = doc.revision();
    if (offFloorFaces_.empty()) return;
    log_(std::to_string(offFloorFaces_.size()) + " of the path's " + std::to_string(doc.mesh().faces.size() - firstNewFace) +
         " quads stand off the walkable floor (marked red): over a wall, a prop or a drop; Ctrl+Z takes the path back");
}

bool TopViewCanvas::offFloor(const NavMeshDocument& doc, int face) const {
    return offFloorRevision_ == doc.revision() && std::binary_search(offFloorFaces_.begin(), offFloorFaces_.end(), face);
}

}  // namespace foldvr::gui
