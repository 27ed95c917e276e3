#pragma once
// The editor window (GLFW + Dear ImGui): a 3D viewport of the project's scene with an orbit camera and a side panel.
// Panels: Project (with the log), Parameters, Top view (navigation-mesh authoring) and a status bar; layers,
// folding and preview (docs/editor.md).
#include <memory>
#include <string>

#include "foldvr/core/authoring/autosave.h"

namespace foldvr::gui {

struct EditorOptions {
    std::string projectPath;     // empty: start without a project
    std::string screenshotPath;  // non-empty: render `frames` frames, save the window as PNG and quit
    int frames = 3;              // 0: save and quit when F12 is pressed (scripted sessions)
    int width = 1280, height = 800;
    double autosaveSeconds = kAutosaveSeconds;  // scripted sessions test recovery with less
    bool frameStatistics = false;  // print frame-time figures on exit (all frames, and those while a job ran)
};

int runEditorApp(const EditorOptions& options);

}  // namespace foldvr::gui
