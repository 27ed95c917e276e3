#pragma once
// The top-view 2D viewport: the floor plan (+X right, +Z down, as the top view of camera.h), a grid, the navigation
// mesh with live validation, the physical space, and the mesh authoring tools. Every edit goes through the
// undoable commands of navmesh_edit.h.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <imgui.h>

#include "foldvr/core/navmesh/navmesh_edit.h"
#include "foldvr/core/project/physical_space.h"
#include "gui/canvas_cache.h"
#include "gui/path_tool.h"

namespace foldvr::gui {

class TopViewPanel {
public:
    enum class Tool { Select, Quad, Rectangle, Extrude, Split, Weld, Path, Space };

    // Errors of refused edits go here (the log panel).
    explicit TopViewPanel(std::function<void(const std::string&)> log) : log_(std::move(log)) {}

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
    using FloorCheck = std::function<std::vector<int>(const RawPolygonMesh& mesh, size_t firstNewFace, double floorHeight)>;
    void setFloorCheck(FloorCheck check) { floorCheck_ = std::move(check); }
    // Centres the view on lo..hi.
    void frame(glm::dvec2 lo, glm::dvec2 hi);
    void clearSelection();
    // Picking from the 3D viewport: selects the face under top-view point p (Shift adds to the selection).
    void selectFaceAt(const NavMeshDocument& doc, glm::dvec2 p, bool add);
    const std::vector<int>& selectedVertices() const { return selectedVertices_; }
    const std::vector<int>& selectedFaces() const { return selectedFaces_; }

    // Draws the window and applies the user's edits to `doc`. The Space tool's drag of `space` comes out as a room
    // edit for the caller to execute (takeRoomEdit): the panel never writes the project.
    void draw(NavMeshDocument& doc, const PhysicalSpace& space);
    struct RoomEdit {
        PhysicalSpace space;
        bool continuesLast = false;  // the same drag as the last edit
    };
    // The room as the Space tool moved it this frame, once; none when it did not move.
    std::optional<RoomEdit> takeRoomEdit() { return std::exchange(roomEdit_, std::nullopt); }

private:
    struct EdgePick {
        int face = -1, edge = -1;  // the face and its local edge index (from corner `edge` to edge + 1)
        int v0 = -1, v1 = -1;
    };

    ImVec2 toScreen(glm::dvec2 p) const;
    glm::dvec2 toWorld(ImVec2 s) const;
    glm::dvec2 snapped(const NavMeshDocument& doc, glm::dvec2 p, const std::vector<int>& ignore = {}) const;
    int pickVertex(const NavMeshDocument& doc, ImVec2 mouse) const;
    int pickFace(const NavMeshDocument& doc, glm::dvec2 p) const;
    EdgePick pickEdge(const NavMeshDocument& doc, ImVec2 mouse, bool boundaryOnly) const;
    glm::dvec2 drawnVertex(const NavMeshDocument& doc, int v) const;  // with the move preview applied
    glm::dvec2 extrudeOffset(const NavMeshDocument& doc) const;

    void drawToolbar(NavMeshDocument& doc);
    void handleView();
    void handleTool(NavMeshDocument& doc);
    void handleSpaceTool(const NavMeshDocument& doc, const PhysicalSpace& space);
    void drawScene(const NavMeshDocument& doc, const PhysicalSpace& space);
    void drawGrid(ImDrawList* list) const;
    void run(NavMeshDocument& doc, std::unique_ptr<EditCommand> command);
    // G, R and S (as Blender's grab, rotate and scale) while the pointer is over the view and vertices are selected:
    // the selection follows the pointer until a click confirms it (one undoable edit) or Esc / right click cancels.
    void handleTransformKeys(NavMeshDocument& doc);
    glm::dvec2 transformed(glm::dvec2 p) const;  // p under the transform in progress
    void sanitiseSelection(const NavMeshDocument& doc);
    void flagOffFloor(const NavMeshDocument& doc, size_t firstNewFace);

    std::function<void(const std::string&)> log_;
    // The Space tool's drag: -1 moves P, 0..3 drags that corner (the opposite one stays), from P as it was.
    std::optional<int> spaceDrag_;
    PhysicalSpace spaceStart_;
    glm::dvec2 spacePress_{0.0};
    bool spaceDragMoved_ = false;  // this drag has produced a room edit already (the next ones continue it)
    std::optional<RoomEdit> roomEdit_;
    Tool tool_ = Tool::Select;
    SnapSettings snap_;

    // View: the top-view point at the canvas centre and the zoom.
    glm::dvec2 centre_{0.0};
    double pixelsPerMetre_ = 20.0;
    ImVec2 canvasMin_{0, 0}, canvasSize_{1, 1};
    bool framed_ = false;

    unsigned background_ = 0;
    glm::dvec2 backgroundLo_{0.0}, backgroundHi_{0.0};
    unsigned overlay_ = 0;
    glm::dvec2 overlayLo_{0.0}, overlayHi_{0.0};
    float overlayOpacity_ = 1.0f;

    std::vector<int> selectedVertices_, selectedFaces_;
    std::vector<int> overlapFaces_;
    FloorCheck floorCheck_;
    std::vector<int> offFloorFaces_;  // of the last path drawn, ascending
    long long offFloorRevision_ = -1;  // the document revision they belong to
    // Interaction in progress.
    bool dragging_ = false;        // moving the selection
    glm::dvec2 dragStart_{0.0};    // snapped top-view point where it started
    glm::dvec2 dragDelta_{0.0};
    std::vector<glm::dvec2> quadCorners_;      // Quad tool: corners clicked so far
    std::optional<glm::dvec2> rectangleStart_; // Rectangle tool
    std::optional<EdgePick> extruding_;        // Extrude tool
    int weldFirst_ = -1;                       // Weld tool: the vertex that goes
    PathTool path_;                            // Path tool: its nodes and width
    std::optional<ImVec2> boxStart_;           // Select tool: a box selection's first corner (screen)
    enum class Transform { None, Grab, Rotate, Scale };
    Transform transform_ = Transform::None;
    glm::dvec2 transformCentre_{0.0}, transformStart_{0.0};  // the selection's centre, the pointer at the key press
    std::vector<Marker> markers_;
    CanvasCache canvas_;  // the floor plan, mesh and P (drawScene)
};

}  // namespace foldvr::gui
