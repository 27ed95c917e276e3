#pragma once
// The top view's Path tool (docs/editor.md "Navigation-mesh tools"): click the nodes of a polyline, Enter or a double
// click makes it a strip of quads (navmesh_edit.h addPath, one undoable edit), Backspace takes the last node back,
// Esc drops them all. The strip's width is the tool's own setting; it is two quads across, split in four as often
// as a generated path network is for the project's room (pathSplitsForRoom), so that drawn and generated paths
// fold alike and join edge to edge.
#include <functional>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>
#include <imgui.h>

#include "foldvr/core/navmesh/navmesh_edit.h"
#include "gui/top_view_tool.h"

namespace foldvr {
struct Scene;
}

namespace foldvr::gui {

// Which faces of a mesh from a first face on stand off `scene`'s walkable floor at a floor height (facesOffTheFloor,
// default generator parameters). `scene` must outlive the returned function.
std::function<std::vector<int>(const RawPolygonMesh&, size_t, double)> floorCheckOver(const Scene& scene);

class PathTool final : public TopViewTool {
public:
    double width = 1.5;  // metres, [0.3, 10]
    double roomShorterSide = 0.0;  // metres, the project's room (set by the top view each frame); 0: no split

    const char* name() const override { return "Path"; }
    // Click adds a node (snapped), Enter or a double click makes the path, Backspace takes the last node back; the
    // faces of a new path off the walkable floor are flagged on the canvas (TopViewCanvas::flagOffFloor).
    void handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) override;
    void cancel() override { nodes_.clear(); }
    // Quads across the strip finish() makes (2 << splits).
    int lanes() const;
    // The toolbar's width field.
    void drawSettings() override;
    // The polyline drawn so far to the pointer, as wide as the strip will be.
    void drawPreview(const NavMeshDocument& doc, const TopViewCanvas& canvas, const ToolPointer& pointer,
                     ImDrawList* list) const override;

    void addNode(glm::dvec2 p) { nodes_.push_back(p); }
    void removeLastNode() {
        if (!nodes_.empty()) nodes_.pop_back();
    }
    const std::vector<glm::dvec2>& nodes() const { return nodes_; }
    // The command for the nodes so far (and clears them), or null with fewer than two.
    std::unique_ptr<EditCommand> finish();

private:
    std::vector<glm::dvec2> nodes_;
};

}  // namespace foldvr::gui
