#pragma once
// The tiled workspace on screen (core workspace_layout.h has the geometry and its storage): each window placed on
// its tile every frame, the splitter handles in the gaps, and the dock's tabs. docs/editor.md "Workspace".
#include "foldvr/core/authoring/workspace_layout.h"

namespace foldvr::gui {

// The next ImGui window goes on `tile`: position and size every frame, never collapsed (the user resizes tiles with
// the splitters, not the windows).
void placeNextWindow(const WorkspaceRect& tile);

// The handles in the gaps between the tiles of `tiles` (laid out from `splits` for a window `width` wide whose area
// between the bars is `areaHeight` tall): dragging one moves its split, clamped to what the layout honours at this
// size. Returns true on the frame a drag ends (the time to save); nothing else changes `splits`.
bool drawSplitters(const WorkspaceTiles& tiles, WorkspaceSplits& splits, float width, float areaHeight);

// What the dock under the 3D viewport shows.
enum class DockPanel { Folding, Preview, ViewLayers };
// The dock's tab row: one tab per panel and the toggle that enlarges the dock over the viewport and the right
// column (for the preview). Returns true when the toggle changed (the time to save).
bool drawDockTabs(const WorkspaceRect& tabs, DockPanel& shown, WorkspaceSplits& splits);

}  // namespace foldvr::gui
