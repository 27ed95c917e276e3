#include "gui/parameters_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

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
    explicit GroupEditor(Group& group) : group_(group) {
        Group defaults;
        visitFields(defaults, [&](const FieldInfo&, auto& value) { defaults_.push_back(describe(value)); });
    }

    bool draw() {
        bool changed = false;
        int reset = -1;
        size_t index = 0;
        visitFields(group_, [&](const FieldInfo& info, auto& value) {
            ImGui::PushID(info.key);
            changed |= edit(info, value);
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
    std::vector<std::string> defaults_;
};

template <class Group> bool section(const char* title, Group& group) {
    if (!ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen)) return false;
    GroupEditor<Group> editor(group);
    return editor.draw();
}

}  // namespace

bool ParametersPanel::draw(Project& project, bool& saveRequested) {
    ImGui::Begin("Parameters");
    if (ImGui::Button("Save project")) saveRequested = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("write the project file atomically (Ctrl+S)");
    bool changed = false;
    changed |= section("Feature map (bake)", project.bake);
    changed |= section("Folding", project.fold);
    changed |= section("Redirected rendering", project.render);
    changed |= section("Walkthrough", project.walk);
    changed |= section("Evaluation", project.evaluation);
    ImGui::End();
    return changed;
}

}  // namespace foldvr::gui
