// The file chooser (path_dialog.h).
#include "gui/path_dialog.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include <imgui.h>

namespace foldvr::gui {
namespace {

namespace fs = std::filesystem;

void copyInto(char* buffer, size_t size, const std::string& text) {
    std::strncpy(buffer, text.c_str(), size - 1);
    buffer[size - 1] = '\0';
}

}  // namespace

void PathDialog::open(std::string title, const std::string& startPath, std::string extension, bool mustExist) {
    title_ = std::move(title);
    extension_ = std::move(extension);
    mustExist_ = mustExist;
    confirmOverwrite_ = false;
    problem_.clear();
    std::error_code ec;
    const fs::path start = fs::absolute(startPath.empty() ? fs::current_path(ec) : fs::path(startPath)).lexically_normal();
    const bool isFolder = fs::is_directory(start, ec);
    copyInto(path_, sizeof path_, isFolder ? "" : start.string());
    list(isFolder ? start.string() : start.parent_path().string());
    pendingOpen_ = true;
}

void PathDialog::list(const std::string& folder) {
    folder_ = folder;
    folders_.clear();
    files_.clear();
    std::error_code ec;
    for (fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;  // hidden files, as file managers do
        std::error_code typeError;
        if (it->is_directory(typeError)) folders_.push_back(name);
        else if (it->path().extension() == extension_) files_.push_back(name);
    }
    if (ec) problem_ = "cannot list " + folder + ": " + ec.message();
    std::sort(folders_.begin(), folders_.end());
    std::sort(files_.begin(), files_.end());
}

std::optional<std::string> PathDialog::confirm() {
    std::string text = path_;
    if (text.empty()) {
        problem_ = "no file given";
        return std::nullopt;
    }
    fs::path p = fs::path(text).is_absolute() ? fs::path(text) : fs::path(folder_) / text;
    if (p.extension() != extension_) p += extension_;
    p = p.lexically_normal();
    std::error_code ec;
    if (mustExist_ && !fs::is_regular_file(p, ec)) {
        problem_ = p.string() + ": no such file";
        return std::nullopt;
    }
    if (!mustExist_) {
        if (!fs::is_directory(p.parent_path(), ec)) {
            problem_ = p.parent_path().string() + ": no such folder";
            return std::nullopt;
        }
        if (fs::exists(p, ec) && !confirmOverwrite_) {
            confirmOverwrite_ = true;
            problem_ = p.filename().string() + " exists: press OK again to replace it";
            return std::nullopt;
        }
    }
    return p.string();
}

std::optional<std::string> PathDialog::draw() {
    if (pendingOpen_) {
        ImGui::OpenPopup(title_.c_str());
        pendingOpen_ = false;
    }
    ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(title_.c_str(), nullptr)) return std::nullopt;
    std::optional<std::string> chosen;
    ImGui::TextWrapped("%s", folder_.c_str());
    if (ImGui::SmallButton("Up")) list(fs::path(folder_).parent_path().string());
    ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 3), true);
    for (const std::string& name : folders_)
        if (ImGui::Selectable((name + "/").c_str())) {
            list((fs::path(folder_) / name).string());
            break;
        }
    for (const std::string& name : files_) {
        if (ImGui::Selectable(name.c_str(), fs::path(path_).filename() == name, ImGuiSelectableFlags_AllowDoubleClick)) {
            copyInto(path_, sizeof path_, (fs::path(folder_) / name).string());
            confirmOverwrite_ = false;
            if (ImGui::IsMouseDoubleClicked(0)) chosen = confirm();
        }
    }
    ImGui::EndChild();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputText("##path", path_, sizeof path_, ImGuiInputTextFlags_EnterReturnsTrue)) chosen = confirm();
    if (ImGui::IsItemEdited()) confirmOverwrite_ = false;
    if (!problem_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", problem_.c_str());
    if (ImGui::Button("OK", ImVec2(90, 0))) chosen = confirm();
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(90, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
    if (chosen) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return chosen;
}

}  // namespace foldvr::gui
