// The Project window's live retune (live_retune.h).
#include "gui/live_retune.h"

#include <imgui.h>

#include "foldvr/core/authoring/tune_loop.h"

namespace foldvr::gui {

void drawLiveRetune(Document& doc, LogContext& log, bool stageJobRunning) {
    bool on = doc.liveRetune != nullptr;
    // The loop reads the mesh as saved, and writes the results a Bake or Fold job writes too.
    const bool blocked = doc.navmesh.dirty() || doc.project().file.empty() || stageJobRunning;
    ImGui::BeginDisabled(blocked && !on);
    if (ImGui::Checkbox("Live retune", &on)) {
        if (on) {
            doc.liveRetune = std::make_unique<TuneLoop>(doc.project());
            log.log(LogLevel::Info, "live retune: started; a change of the weights, the sensitivity exponent or the room refolds from the current result");
        } else {
            doc.liveRetune.reset();
            log.log(LogLevel::Info, "live retune: stopped");
        }
    }
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", blocked && !on ? "save the project and its navigation mesh first, and let the Bake or Fold job end"
                                               : "recompute f, S_i and the folding in the background as the weights, the sensitivity "
                                                 "exponent or the room change, from the current result (needs a bake with its kept terms)");
    if (doc.liveRetune) {
        ImGui::SameLine();
        const bool stale = doc.liveRetune->state() != TuneLoop::State::UpToDate;
        ImGui::TextColored(stale ? ImVec4(1.0f, 0.75f, 0.3f, 1.0f) : ImVec4(0.6f, 0.9f, 0.6f, 1.0f), "%s", doc.liveRetune->message().c_str());
    }
}

bool updateLiveRetune(Document& doc, LogContext& log, double nowSeconds, bool stageJobRunning) {
    if (!doc.liveRetune) return false;
    if (doc.navmesh.dirty() || stageJobRunning) return false;  // paused: see drawLiveRetune
    doc.liveRetune->request(doc.project(), nowSeconds);
    const TuneLoop::State before = doc.liveRetune->state();
    const bool wrote = doc.liveRetune->poll(nowSeconds);
    if (doc.liveRetune->state() == TuneLoop::State::Failed && before != TuneLoop::State::Failed)
        log.log(LogLevel::Warning, doc.liveRetune->message());
    return wrote;
}

}  // namespace foldvr::gui
