#pragma once
// The editor's recent projects (docs/editor.md "Files"): the last kMaxEntries project files opened or saved, newest
// first, kept in the user's configuration folder so they outlive the session. A missing or unreadable list is an
// empty one (it is a convenience, never a reason not to start); saving is atomic.
#include <string>
#include <vector>

namespace foldvr {

class RecentProjects {
public:
    static constexpr size_t kMaxEntries = 10;

    // $XDG_CONFIG_HOME/foldvr/recent.json, else $HOME/.config/foldvr/recent.json; empty when neither is set.
    static std::string defaultStorePath();

    // Loads `storePath` (empty: an in-memory list that is never saved). `problem` tells why a list could not be read.
    explicit RecentProjects(std::string storePath);

    const std::vector<std::string>& paths() const { return paths_; }
    const std::string& problem() const { return problem_; }

    // Moves `projectFile` (made absolute) to the front, drops the oldest beyond kMaxEntries, and saves. A failed save
    // is kept in problem(); the list in memory is updated anyway.
    void add(const std::string& projectFile);
    void remove(const std::string& projectFile);

private:
    void save();

    std::string storePath_;
    std::vector<std::string> paths_;
    std::string problem_;
};

}  // namespace foldvr
