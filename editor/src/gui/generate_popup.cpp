// The "Generate from floor" popup (generate_popup.h).
#include "gui/generate_popup.h"

#include <cstdio>

#include <imgui.h>

#include "foldvr/core/project/context.h"
#include "foldvr/runtime/errors.h"

namespace foldvr::gui {

void GeneratePopup::draw(const Scene& scene, const std::string& sceneName, double roomShorterSide, NavMeshDocument& doc) {
    if (ImGui::Button("Generate from floor...")) ImGui::OpenPopup("generate");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("replace the navigation mesh by quads over the scene's walkable floor (undoable)");
    if (!ImGui::BeginPopup("generate")) return;
    NavMeshGenerationParameters& p = parameters_;
    PathNetworkParameters& paths = pathParameters_;
    ImGui::Checkbox("paths, not the whole floor", &paths_);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the floor's skeleton widened to the path width: paths can be folded into a small room at gain ~1,\n"
                          "a whole floor only shrunk (docs/method.md \"Path networks\")");
    if (paths_) {
        ImGui::SetNextItemWidth(120);
        ImGui::InputDouble("path width (m)", &paths.width, 0.25, 0.5, "%.2f");
        if (p.cellSize > 0.5 * paths.width) p.cellSize = 0.5 * paths.width;  // two quads across at least
    }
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
            if (paths_) {
                paths.roomShorterSide = roomShorterSide;
                const GeneratedPathNetwork g = generatePathNetwork(scene, p, paths, sceneName, quiet);
                doc.execute(replaceMesh(g.navmesh.mesh, "Generate paths"));
                char line[256];
                std::snprintf(line, sizeof line,
                              "generated %zu quads along %.1f m of %.2f m wide paths (Ctrl+Z restores the previous mesh); "
                              "fold.keep_walking_length folds them keeping length; ",
                              g.navmesh.keptCells, g.skeletonLength, paths.width);
                log_(std::string(line) + describePathQuads(g));
                ImGui::CloseCurrentPopup();
                ImGui::EndPopup();
                return;
            }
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
