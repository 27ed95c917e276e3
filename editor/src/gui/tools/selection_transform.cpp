// The G / R / S transform of the selection (tools.h).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "gui/tools/tools.h"

namespace foldvr::gui {

// Rotation in 15 degree steps and scale in 0.1 steps while snapping (Alt: free), as the grid does for moves.
glm::dvec2 SelectionTransform::transformed(const TopViewCanvas& canvas, glm::dvec2 p) const {
    const ImGuiIO& io = ImGui::GetIO();
    const glm::dvec2 mouse = canvas.toWorld(io.MousePos);
    const bool snap = canvas.snap.toGrid && !io.KeyAlt;
    switch (kind_) {
    case Kind::Grab: {
        glm::dvec2 d = mouse - start_;
        if (snap) d = glm::round(d / canvas.snap.gridSize) * canvas.snap.gridSize;
        return p + d;
    }
    case Kind::Rotate: {
        const glm::dvec2 a = start_ - centre_, b = mouse - centre_;
        // Counter-clockwise seen from +Y is clockwise on screen (+Z points down): the sign follows the pointer.
        double angle = std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y);
        if (snap) angle = std::round(angle / (M_PI / 12.0)) * (M_PI / 12.0);
        const double c = std::cos(angle), s = std::sin(angle);
        const glm::dvec2 d = p - centre_;
        return centre_ + glm::dvec2(c * d.x - s * d.y, s * d.x + c * d.y);
    }
    case Kind::Scale: {
        const double r0 = glm::length(start_ - centre_);
        double factor = r0 > 1e-9 ? glm::length(mouse - centre_) / r0 : 1.0;
        if (snap) factor = std::max(0.1, std::round(factor * 10.0) / 10.0);
        return centre_ + factor * (p - centre_);
    }
    case Kind::None:
        break;
    }
    return p;
}

void SelectionTransform::handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer, bool toolBusy) {
    const ImGuiIO& io = ImGui::GetIO();
    const std::vector<int>& selection = canvas.selectedVertices;
    if (kind_ == Kind::None) {
        if (!pointer.hovered || io.WantTextInput || io.KeyCtrl || selection.empty() || toolBusy) return;
        const Kind pressed = ImGui::IsKeyPressed('G', false)   ? Kind::Grab
                             : ImGui::IsKeyPressed('R', false) ? Kind::Rotate
                             : ImGui::IsKeyPressed('S', false) ? Kind::Scale
                                                               : Kind::None;
        if (pressed == Kind::None) return;
        glm::dvec2 centre(0.0);
        for (int v : selection) centre += doc.vertex(v);
        centre_ = centre / double(selection.size());
        start_ = pointer.world;
        kind_ = pressed;
        return;
    }
    if (keyPressed(ImGuiKey_Escape) || ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
        kind_ = Kind::None;
        return;
    }
    if (!ImGui::IsMouseClicked(ImGuiMouseButton_Left)) return;
    // The edit is the transform in progress, applied to the selection's centre and one axis: recovered exactly by
    // the commands of navmesh_edit.h.
    const glm::dvec2 c = centre_, unit = transformed(canvas, c + glm::dvec2(1.0, 0.0)) - transformed(canvas, c);
    const Kind kind = kind_;
    kind_ = Kind::None;
    if (kind == Kind::Grab) {
        const glm::dvec2 d = transformed(canvas, c) - c;
        if (d != glm::dvec2(0.0)) canvas.run(doc, moveVertices(selection, d));
    } else if (kind == Kind::Rotate) {
        const double angle = std::atan2(-unit.y, unit.x);  // counter-clockwise seen from +Y: +X toward -Z
        if (angle != 0.0) canvas.run(doc, rotateVertices(selection, c, angle));
    } else {
        const double factor = glm::length(unit);
        if (factor != 1.0) canvas.run(doc, scaleVertices(selection, c, factor));
    }
}

void SelectionTransform::drawPreview(const TopViewCanvas& canvas, ImDrawList* list) const {
    if (kind_ == Kind::None) return;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    list->AddCircle(canvas.toScreen(centre_), 5.0f, kToolPreviewColour, 0, 2.0f);
    list->AddLine(canvas.toScreen(centre_), mouse, kToolPreviewColour, 1.0f);
    const char* what = kind_ == Kind::Grab ? "move" : kind_ == Kind::Rotate ? "rotate" : "scale";
    list->AddText(ImVec2(mouse.x + 12, mouse.y - 18), kToolPreviewColour, what);
}

}  // namespace foldvr::gui
