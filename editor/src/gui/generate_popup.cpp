// The "Generate from floor" popup (generate_popup.h).
#include "gui/generate_popup.h"

#include <cstdio>

#include <imgui.h>

#include "foldvr/context.h"
#include "foldvr/errors.h"

namespace foldvr::gui {

void GeneratePopup::draw(const Scene& scene, const std::string& sceneName, NavMeshDocument& doc) {
    if (ImGui::Button("Generate from floor...")) ImGui::OpenPopup("generate");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("replace the navigation mesh by quads over the scene's walkable floor (undoable)");
    if (!ImGui::BeginPopup("generate")) return;
    NavMeshGenerationParameters& p = parameters_;
    ImGui::SetNextItemWidth(120);
    ImGui::InputDouble("cell size (m)", &p.cellSize, 0.25, 1.0, "%.2f");
    ImGui::SetNextItemWidth(120);
    ImGui::InputDouble("eye height (m)", &p.eyeHeight, 0.1, 0.5, "%.2f");
    ImGui::SetNextItemWidth(120);
    ImGui::InputDouble("head clearance (m)", &p.headClearance, 0.1, 0.5, "%.2f");
    ImGui::SetNextItemWidth(120);
    ImGui::InputDouble("max slope (deg)", &p.maxSlopeDegrees, 1.0, 5.0, "%.1f");
    if (ImGui::Button("Generate")) {
        try {
            RecordingContext quiet;
            const GeneratedNavMesh g = generateNavMesh(scene, p, sceneName, quiet);
            doc.execute(replaceMesh(g.mesh, "Generate from floor"));
            char line[160];
            std::snprintf(line, sizeof line, "generated %zu quads at floor height %.2f m (Ctrl+Z restores the previous mesh)",
                          g.keptCells, g.floorHeight);
            log_(line);
            ImGui::CloseCurrentPopup();
        } catch (const Error& e) {
            log_(e.what());  // bad parameters or no floor: the mesh is unchanged
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

}  // namespace foldvr::gui
