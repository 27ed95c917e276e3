#pragma once
// The top-view 2D viewport: the floor plan (+X right, +Z down, as the top view of camera.h), a grid, the navigation
// mesh with live validation, the physical space, and the mesh authoring tools (gui/tools/, one file each behind
// top_view_tool.h). Every edit goes through the undoable commands of navmesh_edit.h; a change of the room comes out
// as a room edit for the caller to execute.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <imgui.h>

#include "foldvr/core/navmesh/navmesh_edit.h"
#include "foldvr/core/project/physical_space.h"
#include "gui/canvas_cache.h"
#include "gui/top_view_canvas.h"
#include "gui/tools/path_tool.h"
#include "gui/tools/tools.h"

namespace foldvr::gui {

class TopViewPanel {
public:
    // Errors of refused edits go here (the log panel).
    explicit TopViewPanel(std::function<void(const std::string&)> log);

    // A picture of the scene seen from above (a GL texture) covering the top-view rectangle lo..hi.
    void setBackground(unsigned texture, glm::dvec2 lo, glm::dvec2 hi);
    // An image (row 0 at the top, e.g. a feature layer) drawn over the background with `opacity`; 0 for none.
    void setOverlay(unsigned texture, glm::dvec2 lo, glm::dvec2 hi, float opacity);
    // Points drawn over the mesh: the preview user's virtual position, the inspected viewpoint.
    struct Marker {
        glm::dvec2 position{0.0};
        ImU32 colour = IM_COL32(255, 80, 60, 255);
        std::string label;
    };
    void setMarkers(std::vector<Marker> markers) { markers_ = std::move(markers); }
    // Faces drawn in the overlap colour (the stored folding's near overlaps: docs/method.md "Walking gain and R*"),
    // ascending; empty: none.
    void setOverlapFaces(std::vector<int> faces) { overlapFaces_ = std::move(faces); }
    // Which of the faces from `firstNewFace` on stand off the scene's walkable floor at `floorHeight`
    // (navmesh_autogen.h facesOffTheFloor); the Path tool asks after each path and marks them until the next edit.
    // Unset: no check.
    using FloorCheck = TopViewCanvas::FloorCheck;
    void setFloorCheck(FloorCheck check) { canvas_.setFloorCheck(std::move(check)); }
    // Centres the view on lo..hi.
    void frame(glm::dvec2 lo, glm::dvec2 hi);
    void clearSelection();
    // Picking from the 3D viewport: selects the face under top-view point p (Shift adds to the selection).
    void selectFaceAt(const NavMeshDocument& doc, glm::dvec2 p, bool add);
    const std::vector<int>& selectedVertices() const { return canvas_.selectedVertices; }
    const std::vector<int>& selectedFaces() const { return canvas_.selectedFaces; }

    // Draws the window and applies the user's edits to `doc`. The Space tool's drag of `space` comes out as a room
    // edit for the caller to execute (takeRoomEdit): the panel never writes the project.
    void draw(NavMeshDocument& doc, const PhysicalSpace& space);
    using RoomEdit = SpaceTool::RoomEdit;
    // The room as the Space tool moved it this frame, once; none when it did not move.
    std::optional<RoomEdit> takeRoomEdit() { return space_->takeRoomEdit(); }

private:
    TopViewTool& tool() const { return *tools_[active_]; }
    ToolPointer pointerOverCanvas() const;
    glm::dvec2 drawnVertex(const NavMeshDocument& doc, int v) const;  // with a move in progress applied
    void drawToolbar(const NavMeshDocument& doc);
    void handleView();
    void handleKeys(NavMeshDocument& doc, const ToolPointer& pointer);
    void drawScene(const NavMeshDocument& doc, const PhysicalSpace& space, const ToolPointer& pointer);
    void drawGrid(ImDrawList* list) const;

    TopViewCanvas canvas_;
    std::vector<std::unique_ptr<TopViewTool>> tools_;  // in toolbar order
    size_t active_ = 0;
    SpaceTool* space_ = nullptr;  // owned by tools_
    PathTool* path_ = nullptr;    // owned by tools_
    SelectionTransform transform_;
    bool framed_ = false;

    unsigned background_ = 0;
    glm::dvec2 backgroundLo_{0.0}, backgroundHi_{0.0};
    unsigned overlay_ = 0;
    glm::dvec2 overlayLo_{0.0}, overlayHi_{0.0};
    float overlayOpacity_ = 1.0f;

    std::vector<int> overlapFaces_;
    std::vector<Marker> markers_;
    CanvasCache canvasCache_;  // the floor plan, mesh and P (drawScene)
};

}  // namespace foldvr::gui
