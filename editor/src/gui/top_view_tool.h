#pragma once
// One tool of the top view (docs/editor.md "Navigation-mesh tools"): it reads the pointer over the canvas, edits the
// mesh through the canvas (undoable commands of navmesh_edit.h) and draws its own feedback. The panel keeps one of
// each, forwards the frame's pointer to the chosen one, and tells all of them when their work in progress is dropped.
#include <optional>

#include <glm/vec2.hpp>
#include <imgui.h>

#include "foldvr/core/navmesh/navmesh_edit.h"
#include "gui/top_view_canvas.h"

namespace foldvr::gui {

// The pointer this frame, as the canvas sees it.
struct ToolPointer {
    glm::dvec2 world{0.0};   // under the pointer, on the floor plan
    ImVec2 screen{0, 0};
    bool hovered = false;    // over the canvas
    bool pressed = false;    // left button clicked on the canvas
    bool released = false;   // left button let go (anywhere)
    bool keys = false;       // the window has the keyboard and no text field takes it
};

class TopViewTool {
public:
    virtual ~TopViewTool() = default;
    virtual const char* name() const = 0;
    virtual const char* hint() const { return nullptr; }  // the toolbar button's tooltip
    virtual void handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) = 0;
    // Drops the work in progress (Esc, another tool chosen).
    virtual void cancel() = 0;
    // The selection was cleared (an undo, a pick in the 3D view): work that holds selected vertices stops.
    virtual void selectionCleared() {}
    virtual void drawSettings() {}  // on the toolbar's second line while the tool is chosen
    // Feedback over the canvas while chosen: the pointer's snapped point, what a click would make.
    virtual void drawPreview(const NavMeshDocument& doc, const TopViewCanvas& canvas, const ToolPointer& pointer,
                             ImDrawList* list) const = 0;
    // Where the tool draws vertex v while it moves it (a drag in progress), or none. `moving` says whether it moves
    // any, so the canvas's cached picture is drawn again each frame only then.
    virtual bool moving() const { return false; }
    virtual std::optional<glm::dvec2> movedVertex(const NavMeshDocument& doc, const TopViewCanvas& canvas, int v) const {
        (void)doc, (void)canvas, (void)v;
        return std::nullopt;
    }
    // A vertex the tool holds (the Weld tool's first click), ringed on the canvas; -1 for none.
    virtual int heldVertex() const { return -1; }
};

// The preview colour every tool draws its feedback in.
inline constexpr ImU32 kToolPreviewColour = IM_COL32(120, 255, 140, 255);

}  // namespace foldvr::gui
