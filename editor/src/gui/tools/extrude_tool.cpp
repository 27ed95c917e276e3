// The Extrude tool (tools.h): drag a boundary edge out into a row of quads, one undoable edit.
#include <cmath>

#include <glm/geometric.hpp>

#include "gui/tools/tools.h"

namespace foldvr::gui {
namespace {

class ExtrudeTool final : public TopViewTool {
public:
    const char* name() const override { return "Extrude"; }

    void handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) override {
        if (pointer.pressed) {
            const TopViewCanvas::EdgePick e = canvas.pickEdge(doc, pointer.screen, true);
            if (e.face >= 0) edge_ = e, start_ = pointer.world;
        }
        if (!edge_ || !pointer.released) return;
        const glm::dvec2 offset = sweep(doc, canvas, pointer);
        if (glm::length(offset) > 1e-9) canvas.run(doc, extrudeEdge(edge_->v0, edge_->v1, offset));
        edge_.reset();
    }
    void cancel() override { edge_.reset(); }
    void selectionCleared() override { edge_.reset(); }

    void drawPreview(const NavMeshDocument& doc, const TopViewCanvas& canvas, const ToolPointer& pointer, ImDrawList* list) const override {
        if (!edge_) {
            if (!pointer.hovered) return;
            const TopViewCanvas::EdgePick e = canvas.pickEdge(doc, pointer.screen, true);
            if (e.face >= 0) list->AddLine(canvas.toScreen(doc.vertex(e.v0)), canvas.toScreen(doc.vertex(e.v1)), kToolPreviewColour, 3.0f);
            return;
        }
        const glm::dvec2 a = doc.vertex(edge_->v0), b = doc.vertex(edge_->v1), d = sweep(doc, canvas, pointer);
        const ImVec2 q[4] = {canvas.toScreen(b), canvas.toScreen(a), canvas.toScreen(a + d), canvas.toScreen(b + d)};
        list->AddPolyline(q, 4, kToolPreviewColour, ImDrawFlags_Closed, 2.0f);
    }

private:
    // Along the edge's outward normal (a corridor of straight quads), by whole grid steps when snapping; Shift sweeps
    // freely.
    glm::dvec2 sweep(const NavMeshDocument& doc, const TopViewCanvas& canvas, const ToolPointer& pointer) const {
        const glm::dvec2 a = doc.vertex(edge_->v0), b = doc.vertex(edge_->v1);
        const glm::dvec2 free = pointer.world - start_;
        if (ImGui::GetIO().KeyShift) return canvas.snapped(doc, start_ + free) - start_;
        const glm::dvec2 along = glm::normalize(b - a);
        const glm::dvec2 normal(along.y, -along.x);  // face runs a -> b counter-clockwise: its outside in this frame
        double distance = glm::dot(free, normal);
        if (canvas.snap.toGrid && canvas.snap.gridSize > 0 && !ImGui::GetIO().KeyAlt)
            distance = std::round(distance / canvas.snap.gridSize) * canvas.snap.gridSize;
        return normal * distance;
    }

    std::optional<TopViewCanvas::EdgePick> edge_;
    glm::dvec2 start_{0.0};
};

}  // namespace

std::unique_ptr<TopViewTool> makeExtrudeTool() { return std::make_unique<ExtrudeTool>(); }

}  // namespace foldvr::gui
