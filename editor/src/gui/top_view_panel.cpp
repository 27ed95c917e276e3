#include "gui/top_view_panel.h"

#include "gui/canvas_cache.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace foldvr::gui {
namespace {

constexpr float vertexPickPixels = 7.0f;
constexpr float edgePickPixels = 6.0f;

const ImU32 faceFill = IM_COL32(70, 130, 220, 70);
const ImU32 faceEdge = IM_COL32(120, 170, 255, 200);
const ImU32 badFill = IM_COL32(230, 40, 40, 120);
const ImU32 badEdge = IM_COL32(255, 80, 80, 255);
const ImU32 selectedFill = IM_COL32(255, 160, 40, 110);
const ImU32 overlapFill = IM_COL32(240, 60, 200, 120);  // magenta, as the ghosts another fold shows
const ImU32 selectedVertex = IM_COL32(255, 220, 60, 255);
const ImU32 previewColour = IM_COL32(120, 255, 140, 255);
const ImU32 spaceColour = IM_COL32(60, 230, 120, 255);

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

bool contains(const std::vector<int>& list, int value) { return std::find(list.begin(), list.end(), value) != list.end(); }

void toggle(std::vector<int>& list, int value) {
    auto it = std::find(list.begin(), list.end(), value);
    if (it == list.end()) list.push_back(value); else list.erase(it);
}

bool keyPressed(ImGuiKey key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false); }

}  // namespace

void TopViewPanel::setBackground(unsigned texture, glm::dvec2 lo, glm::dvec2 hi) {
    background_ = texture;
    backgroundLo_ = lo;
    backgroundHi_ = hi;
}

void TopViewPanel::frame(glm::dvec2 lo, glm::dvec2 hi) {
    centre_ = (lo + hi) * 0.5;
    const glm::dvec2 size = glm::max(hi - lo, glm::dvec2(1.0)) * 1.1;
    pixelsPerMetre_ = std::min(canvasSize_.x / size.x, canvasSize_.y / size.y);
    framed_ = canvasSize_.x > 1;  // the canvas size is known only after the first draw: frame again then
}

void TopViewPanel::clearSelection() {
    selectedVertices_.clear();
    selectedFaces_.clear();
    dragging_ = false;
    extruding_.reset();
    weldFirst_ = -1;
}

ImVec2 TopViewPanel::toScreen(glm::dvec2 p) const {
    return ImVec2(float(canvasMin_.x + canvasSize_.x * 0.5 + (p.x - centre_.x) * pixelsPerMetre_),
                  float(canvasMin_.y + canvasSize_.y * 0.5 + (p.y - centre_.y) * pixelsPerMetre_));
}

glm::dvec2 TopViewPanel::toWorld(ImVec2 s) const {
    return centre_ + glm::dvec2(s.x - canvasMin_.x - canvasSize_.x * 0.5, s.y - canvasMin_.y - canvasSize_.y * 0.5) /
                         pixelsPerMetre_;
}

glm::dvec2 TopViewPanel::snapped(const NavMeshDocument& doc, glm::dvec2 p, const std::vector<int>& ignore) const {
    SnapSettings s = snap_;
    s.vertexRadius = vertexPickPixels * 1.5 / pixelsPerMetre_;  // "near" is a screen distance
    if (ImGui::GetIO().KeyAlt) s.toGrid = s.toVertices = false;  // Alt: no snapping, as in most editors
    return snapPoint(doc.mesh(), p, s, ignore).point;
}

int TopViewPanel::pickVertex(const NavMeshDocument& doc, ImVec2 mouse) const {
    int best = -1;
    float bestDistance = vertexPickPixels;
    for (size_t v = 0; v < doc.mesh().vertices.size(); ++v) {
        const ImVec2 s = toScreen(doc.vertex(int(v)));
        const float d = std::hypot(s.x - mouse.x, s.y - mouse.y);
        if (d <= bestDistance) best = int(v), bestDistance = d;
    }
    return best;
}

int TopViewPanel::pickFace(const NavMeshDocument& doc, glm::dvec2 p) const {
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

TopViewPanel::EdgePick TopViewPanel::pickEdge(const NavMeshDocument& doc, ImVec2 mouse, bool boundaryOnly) const {
    const RawPolygonMesh& mesh = doc.mesh();
    const auto use = boundaryOnly ? edgeUse(mesh) : std::unordered_map<std::int64_t, int>{};
    EdgePick best;
    float bestDistance = edgePickPixels;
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

glm::dvec2 TopViewPanel::drawnVertex(const NavMeshDocument& doc, int v) const {
    const glm::dvec2 p = doc.vertex(v);
    if (transform_ != Transform::None && contains(selectedVertices_, v)) return transformed(p);
    return dragging_ && contains(selectedVertices_, v) ? p + dragDelta_ : p;
}

// Rotation in 15 degree steps and scale in 0.1 steps while snapping (Alt: free), as the grid does for moves.
glm::dvec2 TopViewPanel::transformed(glm::dvec2 p) const {
    const ImGuiIO& io = ImGui::GetIO();
    const glm::dvec2 mouse = toWorld(io.MousePos);
    const bool snap = snap_.toGrid && !io.KeyAlt;
    switch (transform_) {
    case Transform::Grab: {
        glm::dvec2 d = mouse - transformStart_;
        if (snap) d = glm::round(d / snap_.gridSize) * snap_.gridSize;
        return p + d;
    }
    case Transform::Rotate: {
        const glm::dvec2 a = transformStart_ - transformCentre_, b = mouse - transformCentre_;
        // Counter-clockwise seen from +Y is clockwise on screen (+Z points down): the sign follows the pointer.
        double angle = std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y);
        if (snap) angle = std::round(angle / (M_PI / 12.0)) * (M_PI / 12.0);
        const double c = std::cos(angle), s = std::sin(angle);
        const glm::dvec2 d = p - transformCentre_;
        return transformCentre_ + glm::dvec2(c * d.x - s * d.y, s * d.x + c * d.y);
    }
    case Transform::Scale: {
        const double r0 = glm::length(transformStart_ - transformCentre_);
        double factor = r0 > 1e-9 ? glm::length(mouse - transformCentre_) / r0 : 1.0;
        if (snap) factor = std::max(0.1, std::round(factor * 10.0) / 10.0);
        return transformCentre_ + factor * (p - transformCentre_);
    }
    case Transform::None:
        break;
    }
    return p;
}

void TopViewPanel::handleTransformKeys(NavMeshDocument& doc) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool hovered = ImGui::IsItemHovered();
    if (transform_ == Transform::None) {
        if (!hovered || io.WantTextInput || io.KeyCtrl || selectedVertices_.empty() || dragging_) return;
        const Transform pressed = ImGui::IsKeyPressed('G', false)   ? Transform::Grab
                                  : ImGui::IsKeyPressed('R', false) ? Transform::Rotate
                                  : ImGui::IsKeyPressed('S', false) ? Transform::Scale
                                                                    : Transform::None;
        if (pressed == Transform::None) return;
        glm::dvec2 centre(0.0);
        for (int v : selectedVertices_) centre += doc.vertex(v);
        transformCentre_ = centre / double(selectedVertices_.size());
        transformStart_ = toWorld(io.MousePos);
        transform_ = pressed;
        return;
    }
    if (keyPressed(ImGuiKey_Escape) || ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
        transform_ = Transform::None;
        return;
    }
    if (!ImGui::IsMouseClicked(ImGuiMouseButton_Left)) return;
    // The edit is the transform in progress, applied to the selection's centre and one axis: recovered exactly by
    // the commands of navmesh_edit.h.
    const glm::dvec2 c = transformCentre_, unit = transformed(c + glm::dvec2(1.0, 0.0)) - transformed(c);
    const Transform kind = transform_;
    transform_ = Transform::None;
    if (kind == Transform::Grab) {
        const glm::dvec2 d = transformed(c) - c;
        if (d != glm::dvec2(0.0)) run(doc, moveVertices(selectedVertices_, d));
    } else if (kind == Transform::Rotate) {
        const double angle = std::atan2(-unit.y, unit.x);  // counter-clockwise seen from +Y: +X toward -Z
        if (angle != 0.0) run(doc, rotateVertices(selectedVertices_, c, angle));
    } else {
        const double factor = glm::length(unit);
        if (factor != 1.0) run(doc, scaleVertices(selectedVertices_, c, factor));
    }
}

// The Extrude tool sweeps along the edge's outward normal (a corridor of straight quads), by whole grid steps when
// snapping; Shift sweeps freely.
glm::dvec2 TopViewPanel::extrudeOffset(const NavMeshDocument& doc) const {
    const glm::dvec2 mouse = toWorld(ImGui::GetIO().MousePos);
    const glm::dvec2 a = doc.vertex(extruding_->v0), b = doc.vertex(extruding_->v1);
    const glm::dvec2 free = mouse - dragStart_;
    if (ImGui::GetIO().KeyShift) return snapped(doc, dragStart_ + free) - dragStart_;
    const glm::dvec2 along = glm::normalize(b - a);
    const glm::dvec2 normal(along.y, -along.x);  // face runs a -> b counter-clockwise: its outside in this frame
    double distance = glm::dot(free, normal);
    if (snap_.toGrid && snap_.gridSize > 0 && !ImGui::GetIO().KeyAlt)
        distance = std::round(distance / snap_.gridSize) * snap_.gridSize;
    return normal * distance;
}

void TopViewPanel::run(NavMeshDocument& doc, std::unique_ptr<EditCommand> command) {
    try {
        doc.execute(std::move(command));
    } catch (const EditError& e) {
        log_(std::string("edit refused: ") + e.what());
    }
    sanitiseSelection(doc);
}

void TopViewPanel::flagOffFloor(const NavMeshDocument& doc, size_t firstNewFace) {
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

void TopViewPanel::sanitiseSelection(const NavMeshDocument& doc) {
    const int nv = int(doc.mesh().vertices.size()), nf = int(doc.mesh().faces.size());
    std::erase_if(selectedVertices_, [&](int v) { return v >= nv; });
    std::erase_if(selectedFaces_, [&](int f) { return f >= nf; });
    if (weldFirst_ >= nv) weldFirst_ = -1;
}

void TopViewPanel::drawToolbar(NavMeshDocument& doc) {
    static const char* names[] = {"Select", "Quad", "Rectangle", "Extrude", "Split", "Weld", "Path", "Space"};
    for (int t = 0; t < 8; ++t) {
        if (t) ImGui::SameLine();
        if (ImGui::RadioButton(names[t], tool_ == Tool(t))) {
            tool_ = Tool(t);
            quadCorners_.clear();
            rectangleStart_.reset();
            extruding_.reset();
            weldFirst_ = -1;
            path_.clear();
            spaceDrag_.reset();
        }
        if (Tool(t) == Tool::Space && ImGui::IsItemHovered()) ImGui::SetTooltip("drag inside P to move it, a corner to resize it");
    }
    // The second line: the settings, then the mesh's validity (the tools take the first line's width).
    ImGui::Checkbox("Snap", &snap_.toGrid);
    snap_.toVertices = snap_.toGrid;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    if (ImGui::InputDouble("grid m", &snap_.gridSize, 0, 0, "%.2f")) snap_.gridSize = std::clamp(snap_.gridSize, 0.01, 100.0);
    if (tool_ == Tool::Path) {
        ImGui::SameLine();
        path_.drawSettings();
    }
    ImGui::SameLine();
    const NavMeshReport& report = doc.report();
    if (report.ok())
        ImGui::TextColored(ImVec4(0.5f, 0.9f, 0.5f, 1), "Valid: %zu quads", doc.mesh().faces.size());
    else
        ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%zu problems: %s", report.issues.size(), report.issues[0].message.c_str());
}

void TopViewPanel::handleView() {
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActive() &&
        (ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0) || ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0)))
        centre_ -= glm::dvec2(io.MouseDelta.x, io.MouseDelta.y) / pixelsPerMetre_;
    if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) {
        // Zoom about the cursor: the point under it stays put.
        const glm::dvec2 before = toWorld(io.MousePos);
        pixelsPerMetre_ = std::clamp(pixelsPerMetre_ * std::pow(1.15, double(io.MouseWheel)), 0.5, 2000.0);
        centre_ += before - toWorld(io.MousePos);
    }
}

void TopViewPanel::handleTool(NavMeshDocument& doc) {
    ImGuiIO& io = ImGui::GetIO();
    const bool hovered = ImGui::IsItemHovered();
    const bool pressed = hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
    const bool released = ImGui::IsMouseReleased(ImGuiMouseButton_Left);
    const glm::dvec2 mouse = toWorld(io.MousePos);

    if (ImGui::IsWindowFocused() && keyPressed(ImGuiKey_Escape)) {
        quadCorners_.clear();
        rectangleStart_.reset();
        extruding_.reset();
        dragging_ = false;
        weldFirst_ = -1;
        boxStart_.reset();
        path_.clear();
    }
    if (ImGui::IsWindowFocused() && !io.WantTextInput && keyPressed(ImGuiKey_Delete) && !selectedFaces_.empty()) {
        run(doc, deleteFaces(selectedFaces_));
        clearSelection();
    }

    switch (tool_) {
    case Tool::Select: {
        if (transform_ != Transform::None) break;  // G / R / S own the pointer until confirmed
        if (pressed && (io.KeyCtrl || (pickVertex(doc, io.MousePos) < 0 && pickFace(doc, mouse) < 0))) {
            // A box selection: from empty floor, or anywhere with Ctrl.
            boxStart_ = io.MousePos;
            if (!io.KeyShift) clearSelection();
            break;
        }
        if (boxStart_) {
            if (released) {
                const ImVec2 a = *boxStart_, b = io.MousePos;
                const ImVec2 lo(std::min(a.x, b.x), std::min(a.y, b.y)), hi(std::max(a.x, b.x), std::max(a.y, b.y));
                const auto inside = [&](int v) {
                    const ImVec2 p = toScreen(doc.vertex(v));
                    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
                };
                for (size_t v = 0; v < doc.mesh().vertices.size(); ++v)
                    if (inside(int(v)) && !contains(selectedVertices_, int(v))) selectedVertices_.push_back(int(v));
                for (size_t f = 0; f < doc.mesh().faces.size(); ++f) {
                    const auto& face = doc.mesh().faces[f];
                    if (!face.empty() && std::all_of(face.begin(), face.end(), inside) && !contains(selectedFaces_, int(f)))
                        selectedFaces_.push_back(int(f));
                }
                boxStart_.reset();
            }
            break;
        }
        if (pressed && io.KeyAlt) {
            // Alt+click: the edge under the pointer (its two vertices), as Blender's Alt+click picks edges.
            const EdgePick e = pickEdge(doc, io.MousePos, false);
            if (!io.KeyShift) clearSelection();
            if (e.face >= 0)
                for (int v : {e.v0, e.v1})
                    if (!contains(selectedVertices_, v)) selectedVertices_.push_back(v);
            break;
        }
        if (pressed) {
            const int v = pickVertex(doc, io.MousePos);
            const int f = v < 0 ? pickFace(doc, mouse) : -1;
            const bool onSelection = (v >= 0 && contains(selectedVertices_, v)) || (f >= 0 && contains(selectedFaces_, f));
            if (io.KeyShift) {
                if (v >= 0) toggle(selectedVertices_, v);
                if (f >= 0) toggle(selectedFaces_, f);
            } else if (!onSelection) {
                clearSelection();
                if (v >= 0) selectedVertices_.push_back(v);
                if (f >= 0) selectedFaces_.push_back(f);
            }
            // A selected face drags its corners.
            for (int face : selectedFaces_)
                for (int c : doc.mesh().faces[size_t(face)])
                    if (!contains(selectedVertices_, c)) selectedVertices_.push_back(c);
            if (!selectedVertices_.empty() && (v >= 0 || f >= 0)) {
                dragging_ = true;
                dragStart_ = v >= 0 ? doc.vertex(v) : snapped(doc, mouse);
                dragDelta_ = glm::dvec2(0.0);
            }
        }
        if (dragging_) {
            dragDelta_ = snapped(doc, mouse, selectedVertices_) - dragStart_;
            if (released) {
                dragging_ = false;
                if (dragDelta_ != glm::dvec2(0.0)) run(doc, moveVertices(selectedVertices_, dragDelta_));
                dragDelta_ = glm::dvec2(0.0);
            }
        }
        break;
    }
    case Tool::Quad:
        if (pressed) {
            quadCorners_.push_back(snapped(doc, mouse));
            if (quadCorners_.size() == 4) {
                run(doc, addQuad({quadCorners_[0], quadCorners_[1], quadCorners_[2], quadCorners_[3]}));
                quadCorners_.clear();
            }
        }
        break;
    case Tool::Path: {
        if (pressed) path_.addNode(snapped(doc, mouse));
        const bool finish = (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) ||
                            (ImGui::IsWindowFocused() && !io.WantTextInput &&
                             (keyPressed(ImGuiKey_Enter) || keyPressed(ImGuiKey_KeyPadEnter)));
        if (ImGui::IsWindowFocused() && !io.WantTextInput && keyPressed(ImGuiKey_Backspace)) path_.removeLastNode();
        if (finish)
            if (std::unique_ptr<EditCommand> command = path_.finish()) {
                const size_t facesBefore = doc.mesh().faces.size();
                const long long revision = doc.revision();
                run(doc, std::move(command));
                if (doc.revision() != revision && floorCheck_) flagOffFloor(doc, facesBefore);
            }
        break;
    }
    case Tool::Rectangle:
        if (pressed) rectangleStart_ = snapped(doc, mouse);
        if (rectangleStart_ && released) {
            const glm::dvec2 end = snapped(doc, mouse);
            if (end.x != rectangleStart_->x && end.y != rectangleStart_->y) run(doc, addRectangle(*rectangleStart_, end));
            rectangleStart_.reset();
        }
        break;
    case Tool::Extrude:
        if (pressed) {
            const EdgePick e = pickEdge(doc, io.MousePos, true);
            if (e.face >= 0) {
                extruding_ = e;
                dragStart_ = mouse;
            }
        }
        if (extruding_ && released) {
            const glm::dvec2 offset = extrudeOffset(doc);
            if (glm::length(offset) > 1e-9) run(doc, extrudeEdge(extruding_->v0, extruding_->v1, offset));
            extruding_.reset();
        }
        break;
    case Tool::Split:
        if (pressed) {
            const EdgePick e = pickEdge(doc, io.MousePos, false);
            if (e.face >= 0) run(doc, splitQuad(e.face, e.edge));
        }
        break;
    case Tool::Weld:
        if (pressed) {
            const int v = pickVertex(doc, io.MousePos);
            if (v >= 0 && weldFirst_ < 0) {
                weldFirst_ = v;
            } else if (v >= 0 && v != weldFirst_) {
                run(doc, weldVertices(v, weldFirst_));  // the first vertex clicked goes onto the second
                weldFirst_ = -1;
                clearSelection();
            }
        }
        break;
    case Tool::Space:
        break;  // handleSpaceTool: it edits the project, not the mesh
    }
}

void TopViewPanel::drawGrid(ImDrawList* list) const {
    // The snapping grid, coarsened by tens until its lines are at least 8 pixels apart.
    double step = snap_.gridSize > 0 ? snap_.gridSize : 1.0;
    while (step * pixelsPerMetre_ < 8.0) step *= 10.0;
    const glm::dvec2 lo = toWorld(canvasMin_);
    const glm::dvec2 hi = toWorld(ImVec2(canvasMin_.x + canvasSize_.x, canvasMin_.y + canvasSize_.y));
    const ImVec2 max(canvasMin_.x + canvasSize_.x, canvasMin_.y + canvasSize_.y);
    for (double x = std::floor(lo.x / step) * step; x <= hi.x; x += step) {
        const bool major = std::abs(std::remainder(x, step * 10.0)) < step * 0.5;
        const float sx = toScreen({x, 0}).x;
        list->AddLine(ImVec2(sx, canvasMin_.y), ImVec2(sx, max.y), major ? IM_COL32(90, 90, 100, 160) : IM_COL32(60, 60, 70, 110));
    }
    for (double z = std::floor(lo.y / step) * step; z <= hi.y; z += step) {
        const bool major = std::abs(std::remainder(z, step * 10.0)) < step * 0.5;
        const float sy = toScreen({0, z}).y;
        list->AddLine(ImVec2(canvasMin_.x, sy), ImVec2(max.x, sy), major ? IM_COL32(90, 90, 100, 160) : IM_COL32(60, 60, 70, 110));
    }
}

void TopViewPanel::selectFaceAt(const NavMeshDocument& doc, glm::dvec2 p, bool add) {
    const int f = pickFace(doc, p);
    if (!add) clearSelection();
    if (f < 0) return;
    toggle(selectedFaces_, f);
    for (int c : doc.mesh().faces[size_t(f)])
        if (!contains(selectedVertices_, c)) selectedVertices_.push_back(c);
}

void TopViewPanel::setOverlay(unsigned texture, glm::dvec2 lo, glm::dvec2 hi, float opacity) {
    overlay_ = texture;
    overlayLo_ = lo;
    overlayHi_ = hi;
    overlayOpacity_ = opacity;
}

void TopViewPanel::drawScene(const NavMeshDocument& doc, const PhysicalSpace& space) {
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImVec2 max(canvasMin_.x + canvasSize_.x, canvasMin_.y + canvasSize_.y);
    list->PushClipRect(canvasMin_, max, true);
    const RawPolygonMesh& mesh = doc.mesh();
    // Faces named by the validation, with their messages for the hover tooltip. Worked out only when the canvas is
    // painted or hovered, not every frame.
    std::vector<std::vector<const NavMeshIssue*>> faceIssues;
    const auto issuesByFace = [&]() -> const std::vector<std::vector<const NavMeshIssue*>>& {
        if (faceIssues.empty() && !mesh.faces.empty()) {
            faceIssues.resize(mesh.faces.size());
            for (const NavMeshIssue& issue : doc.report().issues)
                // A disconnected piece names a face of the main piece as its other face: only the piece is red.
                for (int f : {issue.face, issue.problem == NavMeshProblem::Disconnected ? -1 : issue.otherFace})
                    if (f >= 0 && size_t(f) < mesh.faces.size()) faceIssues[size_t(f)].push_back(&issue);
        }
        return faceIssues;
    };

    // Everything but the pointer's feedback, drawn again only when one of these changes.
    const bool moving = dragging_ || transform_ != Transform::None;
    CanvasKey key;
    key.add(doc.revision()).add(centre_).add(pixelsPerMetre_).add(canvasSize_.x).add(canvasSize_.y).add(background_);
    key.add(overlay_).add(overlayOpacity_).add(snap_.toGrid).add(snap_.gridSize).add(weldFirst_).add(space.width);
    key.add(space.depth).add(space.centre).add(space.rotationDegrees).add(moving);
    key.addAll(selectedVertices_.data(), selectedVertices_.size()).add(int(-1));
    key.addAll(selectedFaces_.data(), selectedFaces_.size()).add(int(-1));
    key.addAll(overlapFaces_.data(), overlapFaces_.size()).add(int(-1));
    key.addAll(offFloorFaces_.data(), offFloorFaces_.size()).add(offFloorRevision_);
    if (moving) key.add(dragDelta_).add(ImGui::GetIO().MousePos.x).add(ImGui::GetIO().MousePos.y).add(ImGui::GetIO().KeyAlt);
    canvas_.draw(list, canvasMin_, canvasSize_, key.value(), [&](ImDrawList& canvas) {
        ImDrawList* list = &canvas;
        list->AddRectFilled(canvasMin_, max, IM_COL32(24, 25, 30, 255));
        if (background_) {
            // GL textures have row 0 at the bottom; the top view's -Z (image top) is at v = 1.
            list->AddImage(ImTextureID(std::uintptr_t(background_)), toScreen(backgroundLo_), toScreen(backgroundHi_),
                           ImVec2(0, 1), ImVec2(1, 0), IM_COL32(255, 255, 255, 150));
        }
        if (overlay_) {
            list->AddImage(ImTextureID(std::uintptr_t(overlay_)), toScreen(overlayLo_), toScreen(overlayHi_), ImVec2(0, 0),
                           ImVec2(1, 1), IM_COL32(255, 255, 255, int(255 * overlayOpacity_)));
        }
        drawGrid(list);
        const auto valid = [&](int v) { return v >= 0 && size_t(v) < mesh.vertices.size(); };
        // Faces are filled without anti-aliased fringes: their outlines (anti-aliased) hide the edges anyway.
        for (size_t f = 0; f < mesh.faces.size(); ++f) {
            std::vector<ImVec2> points;
            for (int v : mesh.faces[f])
                if (valid(v)) points.push_back(toScreen(drawnVertex(doc, v)));
            if (points.size() < 3) continue;
            const bool bad = !issuesByFace()[f].empty() ||
                             (offFloorRevision_ == doc.revision() && std::binary_search(offFloorFaces_.begin(), offFloorFaces_.end(), int(f)));
            const bool selected = contains(selectedFaces_, int(f));
            const bool overlapping = std::binary_search(overlapFaces_.begin(), overlapFaces_.end(), int(f));
            // Concave faces are still filled (as a fan) so the user sees them; they are red anyway.
            list->Flags &= ~ImDrawListFlags_AntiAliasedFill;
            list->AddConvexPolyFilled(points.data(), int(points.size()),
                                      selected ? selectedFill : bad ? badFill : overlapping ? overlapFill : faceFill);
            list->Flags |= ImDrawListFlags_AntiAliasedFill;
            list->AddPolyline(points.data(), int(points.size()), bad ? badEdge : faceEdge, ImDrawFlags_Closed, bad ? 2.0f : 1.0f);
        }
        // Vertices only when they are far enough apart to be told apart.
        if (pixelsPerMetre_ >= 25.0)
            for (size_t v = 0; v < mesh.vertices.size(); ++v)
                list->AddCircleFilled(toScreen(drawnVertex(doc, int(v))), 2.0f, IM_COL32(200, 210, 230, 200));
        for (int v : selectedVertices_) list->AddCircleFilled(toScreen(drawnVertex(doc, v)), 4.0f, selectedVertex);
        if (weldFirst_ >= 0) list->AddCircle(toScreen(doc.vertex(weldFirst_)), 7.0f, selectedVertex, 0, 2.0f);

        // The physical space P.
        const auto corners = space.corners();
        ImVec2 spacePoints[4];
        for (int i = 0; i < 4; ++i) spacePoints[i] = toScreen(corners[size_t(i)]);
        list->AddPolyline(spacePoints, 4, spaceColour, ImDrawFlags_Closed, 2.0f);
        list->AddText(ImVec2(spacePoints[0].x + 4, spacePoints[0].y + 2), spaceColour, "P");
    });

    // Tool previews.
    const ImGuiIO& io = ImGui::GetIO();
    const glm::dvec2 mouse = toWorld(io.MousePos);
    const bool hovered = ImGui::IsItemHovered();
    if (tool_ == Tool::Quad && (!quadCorners_.empty() || hovered)) {
        std::vector<ImVec2> points;
        for (const glm::dvec2& c : quadCorners_) points.push_back(toScreen(c));
        points.push_back(toScreen(snapped(doc, mouse)));
        list->AddPolyline(points.data(), int(points.size()), previewColour, ImDrawFlags_None, 2.0f);
        for (const ImVec2& p : points) list->AddCircleFilled(p, 3.0f, previewColour);
    }
    if (tool_ == Tool::Path && (!path_.nodes().empty() || hovered))
        path_.drawPreview(list, [&](glm::dvec2 p) { return toScreen(p); }, pixelsPerMetre_, snapped(doc, mouse));
    if (tool_ == Tool::Rectangle && rectangleStart_)
        list->AddRect(toScreen(*rectangleStart_), toScreen(snapped(doc, mouse)), previewColour, 0, 0, 2.0f);
    if ((tool_ == Tool::Extrude || tool_ == Tool::Split) && hovered && !extruding_) {
        const EdgePick e = pickEdge(doc, io.MousePos, tool_ == Tool::Extrude);
        if (e.face >= 0) list->AddLine(toScreen(doc.vertex(e.v0)), toScreen(doc.vertex(e.v1)), previewColour, 3.0f);
    }
    if (extruding_) {
        const glm::dvec2 a = doc.vertex(extruding_->v0), b = doc.vertex(extruding_->v1), d = extrudeOffset(doc);
        const ImVec2 q[4] = {toScreen(b), toScreen(a), toScreen(a + d), toScreen(b + d)};
        list->AddPolyline(q, 4, previewColour, ImDrawFlags_Closed, 2.0f);
    }
    if (boxStart_) {
        list->AddRectFilled(*boxStart_, io.MousePos, IM_COL32(120, 170, 255, 40));
        list->AddRect(*boxStart_, io.MousePos, previewColour, 0, 0, 1.5f);
    }
    if (transform_ != Transform::None) {
        list->AddCircle(toScreen(transformCentre_), 5.0f, previewColour, 0, 2.0f);
        list->AddLine(toScreen(transformCentre_), io.MousePos, previewColour, 1.0f);
        const char* what = transform_ == Transform::Grab ? "move" : transform_ == Transform::Rotate ? "rotate" : "scale";
        list->AddText(ImVec2(io.MousePos.x + 12, io.MousePos.y - 18), previewColour, what);
    }
    for (const Marker& m : markers_) {
        list->AddCircleFilled(toScreen(m.position), 5.0f, m.colour);
        list->AddCircle(toScreen(m.position), 6.0f, IM_COL32(0, 0, 0, 200), 0, 1.5f);
        if (!m.label.empty()) list->AddText(ImVec2(toScreen(m.position).x + 8, toScreen(m.position).y - 7), m.colour, m.label.c_str());
    }
    list->PopClipRect();

    // Hover: where the cursor is, and why the face under it is invalid.
    if (hovered && !ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        const int f = pickFace(doc, mouse);
        ImGui::BeginTooltip();
        ImGui::Text("x %.2f  z %.2f m", mouse.x, mouse.y);
        if (f >= 0) {
            ImGui::Text("face %d", f + 1);
            for (const NavMeshIssue* issue : issuesByFace()[size_t(f)])
                ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "%s", issue->message.c_str());
        }
        ImGui::EndTooltip();
    }
}

void TopViewPanel::handleSpaceTool(const NavMeshDocument& doc, const PhysicalSpace& current) {
    if (tool_ != Tool::Space) return;
    const ImGuiIO& io = ImGui::GetIO();
    const glm::dvec2 mouse = toWorld(io.MousePos);
    constexpr float kCornerRadius = 8.0f;  // pixels
    if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        const auto corners = current.corners();
        for (int c = 0; c < 4 && !spaceDrag_; ++c) {
            const ImVec2 s = toScreen(corners[size_t(c)]);
            if (std::hypot(s.x - io.MousePos.x, s.y - io.MousePos.y) <= kCornerRadius) spaceDrag_ = c;
        }
        if (!spaceDrag_ && current.contains(mouse)) spaceDrag_ = -1;
        spaceStart_ = current;
        spacePress_ = mouse;
        spaceDragMoved_ = false;
    }
    if (!spaceDrag_) return;
    PhysicalSpace space = current;
    const glm::dvec2 target = snapped(doc, mouse);
    if (*spaceDrag_ < 0) {
        space.centre = spaceStart_.centre + (snapped(doc, spaceStart_.centre + (mouse - spacePress_)) - spaceStart_.centre);
    } else {
        // The opposite corner stays; width and depth along P's own axes, at least half a metre.
        constexpr double kMinSide = 0.5;
        const glm::dvec2 opposite = spaceStart_.toLocal(spaceStart_.corners()[size_t((*spaceDrag_ + 2) % 4)]);
        const glm::dvec2 dragged = spaceStart_.toLocal(target);
        space.width = std::max(kMinSide, std::abs(dragged.x - opposite.x));
        space.depth = std::max(kMinSide, std::abs(dragged.y - opposite.y));
        const glm::dvec2 sign(dragged.x >= opposite.x ? 1.0 : -1.0, dragged.y >= opposite.y ? 1.0 : -1.0);
        space.centre = spaceStart_.fromLocal(opposite + 0.5 * sign * glm::dvec2(space.width, space.depth));
    }
    if (space.centre != current.centre || space.width != current.width || space.depth != current.depth) {
        roomEdit_ = RoomEdit{space, spaceDragMoved_};
        spaceDragMoved_ = true;
    }
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) spaceDrag_.reset();
}

void TopViewPanel::draw(NavMeshDocument& doc, const PhysicalSpace& space) {
    ImGui::Begin("Top view");
    sanitiseSelection(doc);
    drawToolbar(doc);
    canvasMin_ = ImGui::GetCursorScreenPos();
    canvasSize_ = ImGui::GetContentRegionAvail();
    canvasSize_.x = std::max(canvasSize_.x, 50.0f);
    canvasSize_.y = std::max(canvasSize_.y, 50.0f);
    if (!framed_) {
        glm::dvec2 lo(1e300), hi(-1e300);
        for (const glm::dvec3& v : doc.mesh().vertices) lo = glm::min(lo, glm::dvec2(v.x, v.z)), hi = glm::max(hi, glm::dvec2(v.x, v.z));
        for (const glm::dvec2& c : space.corners()) lo = glm::min(lo, c), hi = glm::max(hi, c);
        frame(lo, hi);
    }
    ImGui::InvisibleButton("canvas", canvasSize_,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    handleView();
    handleTransformKeys(doc);
    handleTool(doc);
    handleSpaceTool(doc, space);
    drawScene(doc, roomEdit_ ? roomEdit_->space : space);  // the drag as it is now, before the caller applies it
    ImGui::End();
}

}  // namespace foldvr::gui
