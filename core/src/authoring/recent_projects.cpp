// The recent-projects list (recent_projects.h).
#include "foldvr/core/authoring/recent_projects.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

namespace fs = std::filesystem;

std::string normalised(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

}  // namespace

std::string RecentProjects::defaultStorePath() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return (fs::path(xdg) / "foldvr" / "recent.json").string();
    if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".config" / "foldvr" / "recent.json").string();
    return "";
}

RecentProjects::RecentProjects(std::string storePath) : storePath_(std::move(storePath)) {
    std::error_code ec;
    if (storePath_.empty() || !fs::exists(storePath_, ec)) return;
    try {
        const nlohmann::json j = nlohmann::json::parse(readWholeFile(storePath_));
        for (const nlohmann::json& entry : j.at("projects"))
            if (entry.is_string() && paths_.size() < kMaxEntries) paths_.push_back(entry.get<std::string>());
    } catch (const std::exception& e) {
        problem_ = storePath_ + ": the recent-projects list is unreadable, starting a new one (" + e.what() + ")";
        paths_.clear();
    }
}

void RecentProjects::add(const std::string& projectFile) {
    const std::string path = normalised(projectFile);
    paths_.erase(std::remove(paths_.begin(), paths_.end(), path), paths_.end());
    paths_.insert(paths_.begin(), path);
    if (paths_.size() > kMaxEntries) paths_.resize(kMaxEntries);
    save();
}

void RecentProjects::remove(const std::string& projectFile) {
    const std::string path = normalised(projectFile);
    paths_.erase(std::remove(paths_.begin(), paths_.end(), path), paths_.end());
    save();
}

void RecentProjects::save() {
    if (storePath_.empty()) return;
    try {
        std::error_code ec;
        fs::create_directories(fs::path(storePath_).parent_path(), ec);
        writeFileAtomically(storePath_, nlohmann::json{{"projects", paths_}}.dump(2) + "\n");
        problem_.clear();
    } catch (const Error& e) {
        problem_ = e.what();
    }
}

}  // namespace foldvr
