#pragma once
// Undo and redo of the project's own edits in the editor (parameters, physical space): the project's JSON before
// each edit is kept and parsed back on undo. The JSON round trip is exact (every field is written with full
// precision and parsed back unchanged), so undoing restores the file byte for byte, as the mesh history does.
#include <string>
#include <vector>

#include "foldvr/core/project/project.h"

namespace foldvr {

class ProjectHistory {
public:
    explicit ProjectHistory(size_t maxSteps = 500) : maxSteps_(maxSteps) {}

    // `before` is the project as it was before the edit named `name`; the redo stack is dropped.
    void record(const Project& before, std::string name);
    bool undo(Project& project);  // false when there is nothing to undo; project.file is kept
    bool redo(Project& project);
    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    std::string undoName() const { return undo_.empty() ? "" : undo_.back().name; }
    std::string redoName() const { return redo_.empty() ? "" : redo_.back().name; }

private:
    struct Step {
        std::string json, name;
    };
    static void restore(Project& project, const std::string& json);

    size_t maxSteps_;
    std::vector<Step> undo_, redo_;
};

}  // namespace foldvr
