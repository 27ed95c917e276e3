// The Select tool (tools.h): click, Shift+click and box selection of vertices and faces, Alt+click an edge's two
// vertices, and a drag of the selection (snapped), one undoable move.
#include <algorithm>

#include "gui/tools/tools.h"

namespace foldvr::gui {
namespace {

class SelectTool final : public TopViewTool {
public:
    const char* name() const override { return "Select"; }

    void handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) override {
        const ImGuiIO& io = ImGui::GetIO();
        if (pointer.pressed && (io.KeyCtrl || (canvas.pickVertex(doc, pointer.screen) < 0 && canvas.pickFace(doc, pointer.world) < 0))) {
            // A box selection: from empty floor, or anywhere with Ctrl.
            boxStart_ = pointer.screen;
            if (!io.KeyShift) clear(canvas);
            return;
        }
        if (boxStart_) {
            if (pointer.released) selectBox(doc, canvas, pointer.screen);
            return;
        }
        if (pointer.pressed && io.KeyAlt) {
            // Alt+click: the edge under the pointer (its two vertices), as Blender's Alt+click picks edges.
            const TopViewCanvas::EdgePick e = canvas.pickEdge(doc, pointer.screen, false);
            if (!io.KeyShift) clear(canvas);
            if (e.face >= 0)
                for (int v : {e.v0, e.v1})
                    if (!listHas(canvas.selectedVertices, v)) canvas.selectedVertices.push_back(v);
            return;
        }
        if (pointer.pressed) press(doc, canvas, pointer);
        if (dragging_) {
            delta_ = canvas.snapped(doc, pointer.world, canvas.selectedVertices) - start_;
            if (pointer.released) {
                dragging_ = false;
                if (delta_ != glm::dvec2(0.0)) canvas.run(doc, moveVertices(canvas.selectedVertices, delta_));
                delta_ = glm::dvec2(0.0);
            }
        }
    }

    void cancel() override {
        dragging_ = false;
        boxStart_.reset();
    }
    void selectionCleared() override { dragging_ = false; }

    void drawPreview(const NavMeshDocument&, const TopViewCanvas&, const ToolPointer& pointer, ImDrawList* list) const override {
        if (!boxStart_) return;
        list->AddRectFilled(*boxStart_, pointer.screen, IM_COL32(120, 170, 255, 40));
        list->AddRect(*boxStart_, pointer.screen, kToolPreviewColour, 0, 0, 1.5f);
    }

    bool moving() const override { return dragging_; }
    std::optional<glm::dvec2> movedVertex(const NavMeshDocument& doc, const TopViewCanvas& canvas, int v) const override {
        if (!dragging_ || !listHas(canvas.selectedVertices, v)) return std::nullopt;
        return doc.vertex(v) + delta_;
    }

private:
    static void clear(TopViewCanvas& canvas) {
        canvas.selectedVertices.clear();
        canvas.selectedFaces.clear();
    }

    void selectBox(const NavMeshDocument& doc, TopViewCanvas& canvas, ImVec2 end) {
        const ImVec2 a = *boxStart_;
        const ImVec2 lo(std::min(a.x, end.x), std::min(a.y, end.y)), hi(std::max(a.x, end.x), std::max(a.y, end.y));
        const auto inside = [&](int v) {
            const ImVec2 p = canvas.toScreen(doc.vertex(v));
            return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
        };
        for (size_t v = 0; v < doc.mesh().vertices.size(); ++v)
            if (inside(int(v)) && !listHas(canvas.selectedVertices, int(v))) canvas.selectedVertices.push_back(int(v));
        for (size_t f = 0; f < doc.mesh().faces.size(); ++f) {
            const auto& face = doc.mesh().faces[f];
            if (!face.empty() && std::all_of(face.begin(), face.end(), inside) && !listHas(canvas.selectedFaces, int(f)))
                canvas.selectedFaces.push_back(int(f));
        }
        boxStart_.reset();
    }

    void press(const NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) {
        const int v = canvas.pickVertex(doc, pointer.screen);
        const int f = v < 0 ? canvas.pickFace(doc, pointer.world) : -1;
        const bool onSelection = (v >= 0 && listHas(canvas.selectedVertices, v)) || (f >= 0 && listHas(canvas.selectedFaces, f));
        if (ImGui::GetIO().KeyShift) {
            if (v >= 0) toggleIn(canvas.selectedVertices, v);
            if (f >= 0) toggleIn(canvas.selectedFaces, f);
        } else if (!onSelection) {
            clear(canvas);
            dragging_ = false;
            if (v >= 0) canvas.selectedVertices.push_back(v);
            if (f >= 0) canvas.selectedFaces.push_back(f);
        }
        // A selected face drags its corners.
        for (int face : canvas.selectedFaces)
            for (int c : doc.mesh().faces[size_t(face)])
                if (!listHas(canvas.selectedVertices, c)) canvas.selectedVertices.push_back(c);
        if (!canvas.selectedVertices.empty() && (v >= 0 || f >= 0)) {
            dragging_ = true;
            start_ = v >= 0 ? doc.vertex(v) : canvas.snapped(doc, pointer.world);
            delta_ = glm::dvec2(0.0);
        }
    }

    bool dragging_ = false;      // moving the selection
    glm::dvec2 start_{0.0};      // snapped top-view point where it started
    glm::dvec2 delta_{0.0};
    std::optional<ImVec2> boxStart_;  // a box selection's first corner (screen)
};

}  // namespace

std::unique_ptr<TopViewTool> makeSelectTool() { return std::make_unique<SelectTool>(); }

}  // namespace foldvr::gui
