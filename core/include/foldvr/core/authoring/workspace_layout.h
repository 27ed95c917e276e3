#pragma once
// The editor's tiled workspace (docs/editor.md "Workspace"): where each window goes in the main window, from the
// window's size and the designer's splits. ImGui 1.86 has no docking, so the editor lays its windows out itself;
// this is that geometry, free of GUI code so it is tested, and its storage in the user's configuration folder.
//
//   +-----------+---------------------+------------+
//   | Project   | 3D viewport         | Top view   |
//   |           |                     |            |
//   +-----------+---------------------+            |
//   | Parameters| dock: Folding,      +------------+
//   |           | Preview, View layers| Layers     |
//   +-----------+---------------------+------------+
//
// With the preview enlarged, the dock takes the whole right of the left column (viewport, top view and layers are
// not shown), so the redirected view beside the conventional one gets most of the window.
#include <string>

namespace foldvr {

struct WorkspaceRect {
    float x = 0, y = 0, width = 0, height = 0;
    float right() const { return x + width; }
    float bottom() const { return y + height; }
};

// The designer's splits, as fractions so that they follow the window's size. Out-of-range values are clamped
// when the layout is computed (and when loaded), never refused.
struct WorkspaceSplits {
    float leftWidth = 0.258f;    // of the window's width: the Project / Parameters column (330 px of 1280)
    float projectHeight = 0.45f; // of the left column's height: the Project window
    float rightWidth = 0.45f;    // of the window's width: the Top view / Layers column (the editing happens there)
    float topViewHeight = 0.8f;  // of the right column's height: the Top view
    float dockHeight = 0.5f;     // of the middle column's height: the dock under the 3D viewport
    bool previewLarge = false;
};

struct WorkspaceTiles {
    WorkspaceRect project, parameters, viewport, dockTabs, dock, topView, layers;
    bool viewportShown = true, rightColumnShown = true;
};

inline constexpr float kWorkspaceGap = 6.0f;          // pixels between tiles: the splitter handles
inline constexpr float kWorkspaceMinimum = 120.0f;    // pixels: no tile narrower or lower (as long as the window allows)
inline constexpr float kWorkspaceDockTabs = 28.0f;    // pixels: the dock's row of tabs

// The tiles of a window `width` x `height` pixels whose menu bar takes `top` and status bar `bottom` pixels. Tiles do
// not overlap, lie inside the area between the bars and are separated by kWorkspaceGap.
WorkspaceTiles layOutWorkspace(float width, float height, float top, float bottom, const WorkspaceSplits& splits);

// The same splits with every fraction clamped to what layOutWorkspace honours for a window of that size.
WorkspaceSplits clampedSplits(WorkspaceSplits splits, float width, float height);

// $XDG_CONFIG_HOME/foldvr/workspace.json, else $HOME/.config/foldvr/workspace.json; empty when neither is set.
std::string defaultWorkspaceStorePath();
// Reads the splits stored at `path`: defaults when the file is missing; defaults and a message in `problem` when it
// is unreadable (the workspace is a convenience, never a reason not to start).
WorkspaceSplits loadWorkspaceSplits(const std::string& path, std::string& problem);
// Saves atomically (creating the folder); returns an empty string, or why it could not.
std::string saveWorkspaceSplits(const std::string& path, const WorkspaceSplits& splits);

}  // namespace foldvr
