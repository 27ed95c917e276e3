#pragma once
// Every parameter of the project (parameter_fields.h), grouped by stage, each with its limits, unit, help and
// default as a tooltip and a reset button. Values are clamped to their limits as they are typed.
#include "foldvr/core/project/project.h"

namespace foldvr::gui {

class ParametersPanel {
public:
    // Draws the window; returns true when a value of `project` changed this frame. `saveRequested` is set when the
    // user pressed Save (the caller saves atomically and reports errors).
    bool draw(Project& project, bool& saveRequested);
};

}  // namespace foldvr::gui
