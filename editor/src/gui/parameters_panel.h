#pragma once
// Every parameter of the project (parameter_fields.h), grouped by stage, each with its limits, unit, help and
// default as a tooltip and a reset button. Values are clamped to their limits as they are typed. The panel edits a
// copy of each group and hands a change back as a command (project_document.h); a value dragged or typed over
// several frames continues one step.
#include <optional>
#include <string>

#include "foldvr/core/project/project.h"
#include "gui/document.h"

namespace foldvr::gui {

class ParametersPanel {
public:
    // Draws the window; returns the change of a parameter group made this frame, if any. `saveRequested` is set when
    // the user pressed Save (the caller saves atomically and reports errors).
    std::optional<ProjectEditRequest> draw(const Project& project, bool& saveRequested);

    // The widget being held (its field's key) and whether it changed a value since it was taken: its next change
    // continues that step.
    struct Gesture {
        std::string key;
        bool edited = false;
    };

private:
    Gesture gesture_;
};

}  // namespace foldvr::gui
