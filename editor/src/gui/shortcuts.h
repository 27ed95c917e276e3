#pragma once
// Window-wide keyboard shortcuts: Ctrl+key pressed this frame (not a key repeat), unless a text field has the
// keyboard. Shared by the Files and the Undo shortcuts.
#include <imgui.h>

namespace foldvr::gui {

inline bool ctrlShortcut(int glfwKey) {
    const ImGuiIO& io = ImGui::GetIO();
    return io.KeyCtrl && !io.WantTextInput && ImGui::IsKeyPressed(glfwKey, false);
}

}  // namespace foldvr::gui
