// The tiled workspace on screen (workspace_tiles.h).
#include "gui/workspace_tiles.h"

#include <imgui.h>

#include <algorithm>

namespace foldvr::gui {
namespace {

constexpr ImGuiWindowFlags kBareWindow = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                                         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                         ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;

// One handle: a bare window over the gap with an invisible button; while it is dragged, `fraction` moves by the
// pointer's motion over `reference` pixels (negated with `inverted`, for splits measured from the far side).
struct Handle {
    bool dragged = false, released = false;
};
Handle splitter(const char* id, const WorkspaceRect& gap, bool vertical, float& fraction, float reference, bool inverted) {
    if (gap.width <= 0.0f || gap.height <= 0.0f || reference <= 0.0f) return {};
    ImGui::SetNextWindowPos(ImVec2(gap.x, gap.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(gap.width, gap.height), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
    ImGui::Begin(id, nullptr, kBareWindow);
    ImGui::InvisibleButton("##handle", ImVec2(gap.width, gap.height));
    const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
    if (hovered || active) {
        ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
        ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(gap.x, gap.y), ImVec2(gap.right(), gap.bottom()),
                                                  ImGui::GetColorU32(active ? ImGuiCol_SeparatorActive : ImGuiCol_SeparatorHovered));
    }
    if (active) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        fraction += (inverted ? -1.0f : 1.0f) * (vertical ? d.x : d.y) / reference;
    }
    const bool released = ImGui::IsItemDeactivated();
    ImGui::End();
    ImGui::PopStyleVar(2);
    return {active, released};
}

}  // namespace

void placeNextWindow(const WorkspaceRect& tile) {
    ImGui::SetNextWindowPos(ImVec2(tile.x, tile.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(std::max(1.0f, tile.width), std::max(1.0f, tile.height)), ImGuiCond_Always);
    ImGui::SetNextWindowCollapsed(false, ImGuiCond_Always);
}

bool drawSplitters(const WorkspaceTiles& t, WorkspaceSplits& s, float width, float areaHeight) {
    const float g = kWorkspaceGap;
    const float top = t.project.y, bottom = t.parameters.bottom();
    bool dragged = false, released = false;
    const auto take = [&](Handle h) { dragged |= h.dragged, released |= h.released; };
    take(splitter("##split left", {t.project.right(), top, g, bottom - top}, true, s.leftWidth, width, false));
    take(splitter("##split project", {t.project.x, t.project.bottom(), t.project.width, g}, false, s.projectHeight, areaHeight, false));
    if (t.rightColumnShown) {
        take(splitter("##split right", {t.viewport.right(), top, g, bottom - top}, true, s.rightWidth, width, true));
        take(splitter("##split top view", {t.topView.x, t.topView.bottom(), t.topView.width, g}, false, s.topViewHeight, areaHeight, false));
    }
    if (t.viewportShown)
        take(splitter("##split dock", {t.viewport.x, t.viewport.bottom(), t.viewport.width, g}, false, s.dockHeight, areaHeight, true));
    // Only a drag changes the splits: a window too small for them lays them out clamped but keeps them as they are,
    // so that the next, larger window gets them back.
    if (dragged) s = clampedSplits(s, width, areaHeight);
    return released;
}

bool drawDockTabs(const WorkspaceRect& tabs, DockPanel& shown, WorkspaceSplits& s) {
    ImGui::SetNextWindowPos(ImVec2(tabs.x, tabs.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(std::max(1.0f, tabs.width), std::max(1.0f, tabs.height)), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 3));
    ImGui::Begin("##dock tabs", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove);
    static const char* const kNames[] = {"Folding", "Preview", "View layers"};
    for (int i = 0; i < 3; ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::RadioButton(kNames[i], shown == DockPanel(i))) shown = DockPanel(i);
    }
    ImGui::SameLine(0.0f, 24.0f);
    bool changed = ImGui::Checkbox("enlarge", &s.previewLarge);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("give the dock the window's right part (the 3D viewport and the top view make room),\n"
                          "e.g. for a large redirected preview beside the conventional one");
    ImGui::End();
    ImGui::PopStyleVar();
    return changed;
}

}  // namespace foldvr::gui
