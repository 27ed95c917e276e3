// The Path tool (path_tool.h).
#include "gui/tools/path_tool.h"

#include <algorithm>

#include "foldvr/core/navmesh/navmesh_autogen.h"
#include "foldvr/core/scene/scene.h"

namespace foldvr::gui {

std::function<std::vector<int>(const RawPolygonMesh&, size_t, double)> floorCheckOver(const Scene& scene) {
    return [&scene](const RawPolygonMesh& mesh, size_t firstNewFace, double floorHeight) {
        return facesOffTheFloor(scene, mesh, firstNewFace, floorHeight, NavMeshGenerationParameters{});
    };
}

std::unique_ptr<EditCommand> PathTool::finish() {
    if (nodes_.size() < 2) return nullptr;
    // Two quads across, the most a path may have for its quads to be at most half its width long, then split.
    const double quadLength = 0.5 * width;
    std::unique_ptr<EditCommand> command = addPath(nodes_, width, quadLength, pathSplitsForRoom(quadLength, width, roomShorterSide));
    nodes_.clear();
    return command;
}

int PathTool::lanes() const { return 2 << pathSplitsForRoom(0.5 * width, width, roomShorterSide); }

void PathTool::drawSettings() {
    ImGui::SetNextItemWidth(70);
    if (ImGui::InputDouble("path width m", &width, 0, 0, "%.2f")) width = std::clamp(width, 0.3, 10.0);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("click the path's nodes, Enter or double click to make it, Backspace takes a node back;\n"
                          "%d quads across, fine enough for the turns of a %.1f m room", lanes(), roomShorterSide);
    ImGui::SameLine();
    ImGui::TextDisabled("%d across", lanes());
}

void PathTool::handle(NavMeshDocument& doc, TopViewCanvas& canvas, const ToolPointer& pointer) {
    if (pointer.pressed) addNode(canvas.snapped(doc, pointer.world));
    const bool finishing = (pointer.hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) ||
                           (pointer.keys && (keyPressed(ImGuiKey_Enter) || keyPressed(ImGuiKey_KeyPadEnter)));
    if (pointer.keys && keyPressed(ImGuiKey_Backspace)) removeLastNode();
    if (!finishing) return;
    if (std::unique_ptr<EditCommand> command = finish()) {
        const size_t facesBefore = doc.mesh().faces.size();
        const long long revision = doc.revision();
        canvas.run(doc, std::move(command));
        if (doc.revision() != revision) canvas.flagOffFloor(doc, facesBefore);
    }
}

void PathTool::drawPreview(const NavMeshDocument& doc, const TopViewCanvas& canvas, const ToolPointer& pointer,
                           ImDrawList* list) const {
    if (nodes_.empty() && !pointer.hovered) return;
    std::vector<ImVec2> points;
    for (const glm::dvec2& n : nodes_) points.push_back(canvas.toScreen(n));
    points.push_back(canvas.toScreen(canvas.snapped(doc, pointer.world)));
    const float band = std::max(2.0f, float(width * canvas.pixelsPerMetre));
    list->AddPolyline(points.data(), int(points.size()), IM_COL32(120, 255, 140, 60), ImDrawFlags_None, band);
    list->AddPolyline(points.data(), int(points.size()), kToolPreviewColour, ImDrawFlags_None, 2.0f);
    for (const ImVec2& p : points) list->AddCircleFilled(p, 3.0f, kToolPreviewColour);
}

}  // namespace foldvr::gui
