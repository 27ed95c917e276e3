#pragma once
// One undo order over the editor's two histories, the navigation mesh's (navmesh_edit.h) and the project's
// (project_document.h), so Ctrl+Z undoes the latest edit whichever it was.
#include <optional>
#include <vector>

namespace foldvr::gui {

class EditJournal {
public:
    enum class Kind { Mesh, Project };

    void edited(Kind kind) {
        undo_.push_back(kind);
        redo_.clear();
    }
    // Which history to undo (or redo) next, moved to the other stack; none when empty.
    std::optional<Kind> undo() { return move(undo_, redo_); }
    std::optional<Kind> redo() { return move(redo_, undo_); }
    std::optional<Kind> nextUndo() const { return undo_.empty() ? std::nullopt : std::optional<Kind>(undo_.back()); }
    std::optional<Kind> nextRedo() const { return redo_.empty() ? std::nullopt : std::optional<Kind>(redo_.back()); }

private:
    static std::optional<Kind> move(std::vector<Kind>& from, std::vector<Kind>& to) {
        if (from.empty()) return std::nullopt;
        const Kind k = from.back();
        from.pop_back();
        to.push_back(k);
        return k;
    }
    std::vector<Kind> undo_, redo_;
};

}  // namespace foldvr::gui
