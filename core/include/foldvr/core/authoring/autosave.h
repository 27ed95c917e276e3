#pragma once
// Autosave and crash recovery for the editor (docs/editor.md "Files"). While a project has unsaved edits the editor
// writes them, every kAutosaveSeconds, to a side file beside the project, "<project file>.autosave": the project as
// edited and, when it differs from its file, the navigation mesh as edited. Saving or discarding the edits removes
// the side file, so one that exists when a project opens means the last session ended without saving: the editor
// offers to recover from it. The project file and the mesh's OBJ are never touched by an autosave.
#include <optional>
#include <string>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/project.h"

namespace foldvr {

constexpr double kAutosaveSeconds = 30.0;  // a crash loses at most this much work; short enough to matter, long
                                           // enough that a large mesh's write (~10 ms) stays unnoticed

std::string autosavePath(const std::string& projectFile);

// Atomic. `editedMesh` is null when the mesh has no unsaved edits.
void writeAutosave(const Project& edited, const RawPolygonMesh* editedMesh);

struct RecoveredEdits {
    Project project;                       // file = the project file it belongs to
    std::optional<RawPolygonMesh> navmesh; // present when the mesh had unsaved edits
    std::string savedAt;                   // when the autosave was written, UTC ISO 8601
};
// nullopt when there is no side file; throws InputError naming the side file when it is corrupt (the caller may
// then discard it).
std::optional<RecoveredEdits> readAutosave(const std::string& projectFile);

// Removes the side file, if any.
void discardAutosave(const std::string& projectFile);

}  // namespace foldvr
