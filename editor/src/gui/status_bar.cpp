#include "gui/status_bar.h"

#include <algorithm>

#include <imgui.h>

namespace foldvr::gui {

void StatusBar::draw(const StatusInfo& info) {
    const ImGuiIO& io = ImGui::GetIO();
    // Fixed along the bottom, whatever the other panels do.
    ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - height), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, height), ImGuiCond_Always);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus;
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
    ImGui::Begin("##status", nullptr, flags);
    ImGui::Text("%s%s", info.project.empty() ? "no project" : info.project.c_str(), info.dirty ? " *" : "");
    ImGui::SameLine(260);
    if (info.job.empty()) {
        ImGui::TextDisabled("no job running");
    } else {
        ImGui::Text("%s", info.job.c_str());
        ImGui::SameLine();
        ImGui::ProgressBar(info.progress, ImVec2(160, 0));
    }
    ImGui::SameLine(std::max(560.0f, ImGui::GetCursorPosX() + 16.0f));  // after the job, however long its label
    ImGui::TextUnformatted(info.message.c_str());
    ImGui::End();
    ImGui::PopStyleVar();
}

}  // namespace foldvr::gui
