#pragma once
// A modal "choose a file" popup for Open and Save As. Dear ImGui has no file dialog and a native one would pull in
// a toolkit (GTK), so this is the small one authoring tools built on ImGui use: a path field (typed or pasted), the
// folder's subfolders and matching files to click through, and OK / Cancel.
#include <optional>
#include <string>
#include <vector>

namespace foldvr::gui {

class PathDialog {
public:
    // Opens on the next draw(). `extension` (".foldvr") filters the listing and is appended to a typed name that
    // lacks it. mustExist: Open (the file must exist) rather than Save As (it may not; an existing one is confirmed).
    void open(std::string title, const std::string& startPath, std::string extension, bool mustExist);
    // Draws the popup while it is open; returns the chosen absolute path once, on the frame it was confirmed.
    std::optional<std::string> draw();

private:
    void list(const std::string& folder);
    std::optional<std::string> confirm();

    std::string title_, extension_;
    bool mustExist_ = true, pendingOpen_ = false, confirmOverwrite_ = false;
    char path_[1024] = {};
    std::string folder_, problem_;
    std::vector<std::string> folders_, files_;  // names in folder_
};

}  // namespace foldvr::gui
