#pragma once
// The Project window's "Live retune" (docs/editor.md "Live retune"): the checkbox and status line of the document's
// TuneLoop (core tune_loop.h), and its per-frame update. The loop follows the project as edited; it needs a bake
// that kept its terms and the navigation mesh as saved.
#include "gui/document.h"

namespace foldvr::gui {

// The checkbox and the loop's status; starting the loop when it is ticked, ending it when unticked.
void drawLiveRetune(Document& doc, LogContext& log, bool stageJobRunning);
// Hands the edited project to the loop and polls it; true when it wrote new results this frame.
bool updateLiveRetune(Document& doc, LogContext& log, double nowSeconds, bool stageJobRunning);

}  // namespace foldvr::gui
