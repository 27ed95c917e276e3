// The Path tool (path_tool.h).
#include "gui/path_tool.h"

#include <algorithm>

#include <glm/common.hpp>

#include "foldvr/navmesh_autogen.h"
#include "foldvr/scene.h"

namespace foldvr::gui {

std::function<std::vector<int>(const RawPolygonMesh&, size_t)> floorCheckOver(const Scene& scene) {
    return [&scene](const RawPolygonMesh& mesh, size_t firstNewFace) {
        std::vector<glm::dvec2> points;
        double height = 0.0;
        for (const glm::dvec3& v : mesh.vertices) height += v.y;
        height = mesh.vertices.empty() ? 0.0 : height / double(mesh.vertices.size());
        for (size_t f = firstNewFace; f < mesh.faces.size(); ++f) {
            glm::dvec2 centre(0.0);
            for (const int v : mesh.faces[f]) centre += glm::dvec2(mesh.vertices[size_t(v)].x, mesh.vertices[size_t(v)].z);
            centre /= double(mesh.faces[f].size());
            points.push_back(centre);
            for (const int v : mesh.faces[f])
                points.push_back(glm::mix(glm::dvec2(mesh.vertices[size_t(v)].x, mesh.vertices[size_t(v)].z), centre, 0.25));
        }
        const std::vector<char> stands = standsOnFloor(scene, points, height, NavMeshGenerationParameters{});
        std::vector<int> off;
        size_t k = 0;
        for (size_t f = firstNewFace; f < mesh.faces.size(); ++f) {
            bool on = true;
            for (size_t i = 0; i <= mesh.faces[f].size(); ++i) on = on && stands[k++];
            if (!on) off.push_back(int(f));
        }
        return off;
    };
}

std::unique_ptr<EditCommand> PathTool::finish() {
    if (nodes_.size() < 2) return nullptr;
    // Two quads across, the most a path may have for its quads to be at most half its width long.
    std::unique_ptr<EditCommand> command = addPath(nodes_, width, 0.5 * width);
    nodes_.clear();
    return command;
}

void PathTool::drawSettings() {
    ImGui::SetNextItemWidth(70);
    if (ImGui::InputDouble("path width m", &width, 0, 0, "%.2f")) width = std::clamp(width, 0.3, 10.0);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("click the path's nodes, Enter or double click to make it, Backspace takes a node back");
}

void PathTool::drawPreview(ImDrawList* list, const std::function<ImVec2(glm::dvec2)>& toScreen, double pixelsPerMetre,
                           glm::dvec2 pointer) const {
    std::vector<ImVec2> points;
    for (const glm::dvec2& n : nodes_) points.push_back(toScreen(n));
    points.push_back(toScreen(pointer));
    const float band = std::max(2.0f, float(width * pixelsPerMetre));
    list->AddPolyline(points.data(), int(points.size()), IM_COL32(120, 255, 140, 60), ImDrawFlags_None, band);
    list->AddPolyline(points.data(), int(points.size()), IM_COL32(120, 255, 140, 255), ImDrawFlags_None, 2.0f);
    for (const ImVec2& p : points) list->AddCircleFilled(p, 3.0f, IM_COL32(120, 255, 140, 255));
}

}  // namespace foldvr::gui
