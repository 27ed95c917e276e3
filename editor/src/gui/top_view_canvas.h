#pragma once
// The top view's canvas as its tools see it (top_view_tool.h): the floor plan on the screen (+X right, +Z down, as
// the top view of camera.h), snapping and picking in screen distances, the selection, and running an edit of the mesh
// with refusals logged. The panel owns it and moves the view; the tools read it and edit through it.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <imgui.h>

#include "foldvr/core/navmesh/navmesh_edit.h"

namespace foldvr::gui {

class TopViewCanvas {
public:
    struct EdgePick {
        int face = -1, edge = -1;  // the face and its local edge index (from corner `edge` to edge + 1)
        int v0 = -1, v1 = -1;
    };
    // Which of the faces from `firstNewFace` on stand off the scene's walkable floor at `floorHeight`.
    using FloorCheck = std::function<std::vector<int>(const RawPolygonMesh& mesh, size_t firstNewFace, double floorHeight)>;

    explicit TopViewCanvas(std::function<void(const std::string&)> log) : log_(std::move(log)) {}

    // The view: the floor-plan point at the canvas centre, the zoom and the canvas's rectangle on the screen.
    glm::dvec2 centre{0.0};
    double pixelsPerMetre = 20.0;
    ImVec2 canvasMin{0, 0}, canvasSize{1, 1};
    SnapSettings snap;

    ImVec2 toScreen(glm::dvec2 p) const;
    glm::dvec2 toWorld(ImVec2 s) const;
    // p snapped to the grid and to vertices near it on the screen (none with Alt held), `ignore` left out.
    glm::dvec2 snapped(const NavMeshDocument& doc, glm::dvec2 p, const std::vector<int>& ignore = {}) const;
    int pickVertex(const NavMeshDocument& doc, ImVec2 mouse) const;  // -1: none within a few pixels
    int pickFace(const NavMeshDocument& doc, glm::dvec2 p) const;    // -1: none
    EdgePick pickEdge(const NavMeshDocument& doc, ImVec2 mouse, bool boundaryOnly) const;

    // Executes the edit; a refusal goes to the log. The selection is then cut to what still exists.
    void run(NavMeshDocument& doc, std::unique_ptr<EditCommand> command);
    void log(const std::string& message) const { log_(message); }

    std::vector<int> selectedVertices, selectedFaces;
    void sanitiseSelection(const NavMeshDocument& doc);

    // The faces of the last path drawn that stand off the floor (ascending), marked until the next edit.
    void setFloorCheck(FloorCheck check) { floorCheck_ = std::move(check); }
    bool canCheckFloor() const { return bool(floorCheck_); }
    void flagOffFloor(const NavMeshDocument& doc, size_t firstNewFace);
    bool offFloor(const NavMeshDocument& doc, int face) const;
    const std::vector<int>& offFloorFaces() const { return offFloorFaces_; }
    long long offFloorRevision() const { return offFloorRevision_; }

private:
    std::function<void(const std::string&)> log_;
    FloorCheck floorCheck_;
    std::vector<int> offFloorFaces_;
    long long offFloorRevision_ = -1;  // the document revision they belong to
};

// Small helpers the tools share.
bool listHas(const std::vector<int>& list, int value);
void toggleIn(std::vector<int>& list, int value);
bool keyPressed(ImGuiKey key);

}  // namespace foldvr::gui
