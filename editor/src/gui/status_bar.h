#pragma once
// The status bar along the bottom of the window: the project, its unsaved-changes marker, the running job and the
// last message.
#include <string>

namespace foldvr::gui {

struct StatusInfo {
    std::string project;   // file name, or empty
    bool dirty = false;    // unsaved changes (project or navigation mesh)
    std::string job;       // the running job, or empty
    float progress = 0.0f; // of the job, 0..1
    std::string message;   // the last log line
};

class StatusBar {
public:
    static constexpr float height = 26.0f;
    void draw(const StatusInfo& info);
};

}  // namespace foldvr::gui
