#include "gui/parameters_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "foldvr/core/authoring/project_document.h"
#include "foldvr/core/project/parameter_fields.h"

namespace foldvr::gui {
namespace {

std::string describe(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}
std::string describe(int value) { return std::to_string(value); }
std::string describe(bool value) { return value ? "on" : "off"; }

// One row per field: the widget, a tooltip and a reset button. The defaults come from a default-constructed group
// visited in the same order, so they cannot drift from parameters.h.
template <class Group> class GroupEditor {
public:
    GroupEditor(Group& group, ParametersPanel::Gesture& gesture) : group_(group), gesture_(gesture) {
        Group defaults;
        visitFields(defaults, [&](const FieldInfo&, auto& value) { defaults_.push_back(describe(value)); });
    }

    // Whether a value changed, and whether that change continues the held widget's earlier one.
    bool draw(bool& continuesLast) {
        bool changed = false;
        int reset = -1;
        size_t index = 0;
        visitFields(group_, [&](const FieldInfo& info, auto& value) {
            ImGui::PushID(info.key);
            const bool edited = edit(info, value);
            if (ImGui::IsItemActivated()) gesture_ = {info.key, false};
            if (edited) {
                continuesLast = gesture_.key == info.key && gesture_.edited;
                if (gesture_.key == info.key) gesture_.edited = true;
                changed = true;
            }
            if (ImGui::IsItemDeactivated() && gesture_.key == info.key) gesture_ = {};
            tooltip(info, index);
            ImGui::SameLine();
            if (ImGui::SmallButton("R")) reset = int(index);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("reset to the default, %s", defaults_[index].c_str());
            ImGui::PopID();
            ++index;
        });
        if (reset >= 0) {
            // Copy that one field from a default group, visiting both in step.
            Group defaults;
            std::vector<void*> fresh;
            visitFields(defaults, [&](const FieldInfo&, auto& value) { fresh.push_back(&value); });
            int i = 0;
            visitFields(group_, [&](const FieldInfo&, auto& value) {
                if (i++ == reset) value = *static_cast<std::decay_t<decltype(value)>*>(fresh[size_t(reset)]);
            });
            changed = true;
            continuesLast = false;
        }
        return changed;
    }

private:
    void tooltip(const FieldInfo& info, size_t index) const {
        if (!ImGui::IsItemHovered()) return;
        ImGui::BeginTooltip();
        ImGui::TextUnformatted(info.help);
        ImGui::Text("range %g to %g %s, default %s", info.min, info.max, info.unit, defaults_[index].c_str());
        ImGui::EndTooltip();
    }

    static bool edit(const FieldInfo& info, double& value) {
        ImGui::SetNextItemWidth(110);
        // Log-scaled drags for ranges over several decades (tolerance, stiffness).
        const ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp | (info.max / std::max(info.min, 1e-12) > 1e3 ? ImGuiSliderFlags_Logarithmic : 0);
        const double speed = (info.max - info.min) / 500.0;
        return ImGui::DragScalar(info.key, ImGuiDataType_Double, &value, float(speed), &info.min, &info.max, "%.4g", flags);
    }
    static bool edit(const FieldInfo& info, int& value) {
        ImGui::SetNextItemWidth(110);
        const int lo = int(info.min), hi = int(info.max);
        return ImGui::DragInt(info.key, &value, 1.0f, lo, hi, "%d", ImGuiSliderFlags_AlwaysClamp);
    }
    static bool edit(const FieldInfo& info, bool& value) { return ImGui::Checkbox(info.key, &value); }

    Group& group_;
    ParametersPanel::Gesture& gesture_;
    std::vector<std::string> defaults_;
};

// One group's section: its widgets over a copy of the group, and the command that sets the edited copy.
template <class Group>
void section(const char* title, const Project& project, const Group& group, ParametersPanel::Gesture& gesture,
             std::optional<ProjectEditRequest>& request) {
    if (!ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen)) return;
    Group edited = group;
    GroupEditor<Group> editor(edited, gesture);
    bool continuesLast = false;
    if (editor.draw(continuesLast) && !request) request = ProjectEditRequest{setParameters(project, edited), continuesLast};
}

}  // namespace

std::optional<ProjectEditRequest> ParametersPanel::draw(const Project& project, bool& saveRequested) {
    ImGui::Begin("Parameters");
    if (ImGui::Button("Save project")) saveRequested = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("write the project file atomically (Ctrl+S)");
    std::optional<ProjectEditRequest> request;  // one widget changes per frame; the first one found is kept
    section("Feature map (bake)", project, project.bake, gesture_, request);
    section("Folding", project, project.fold, gesture_, request);
    section("Redirected rendering", project, project.render, gesture_, request);
    section("Walkthrough", project, project.walk, gesture_, request);
    section("Evaluation", project, project.evaluation, gesture_, request);
    ImGui::End();
    return request;
}

}  // namespace foldvr::gui
