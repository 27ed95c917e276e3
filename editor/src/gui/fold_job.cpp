// The background fold (fold_job.h).
#include "gui/fold_job.h"

#include <cstdio>

#include <imgui.h>

#include "foldvr/fold_stage.h"

namespace foldvr::gui {

void FoldJob::drawControls(const Project& project, bool unsaved) {
    if (job_) {
        if (ImGui::Button("Cancel fold")) job_->cancel();
        return;
    }
    ImGui::BeginDisabled(unsaved);
    if (ImGui::Button("Fold")) {
        const Project copy = project;  // the worker folds what was saved, whatever the UI edits meanwhile
        job_ = std::make_unique<BackgroundJob>("fold", [copy](Context& context) {
            const FoldStageResult result = foldProject(copy, true, FoldMethod::MassSpring, context);
            const FoldRun& run = result.chosen();
            char line[256];
            std::snprintf(line, sizeof line, "%s: avg angle change %.2f deg with FG, %.2f without; solver %.1f s",
                          run.report.fitted ? "fitted and saved" : "did not fit", run.distortion.all.average,
                          result.withoutGuidance.distortion.all.average, result.withGuidance.solverSeconds);
            context.info(line);
            if (!run.report.fitted) context.warn(run.report.problem);
        });
        stage_.clear();
        progress_ = 0.0f;
    }
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip(unsaved ? "save first: the fold reads the project and mesh as saved"
                                  : "Step 2 with and without feature guidance, in the background (as foldvr fold)");
}

bool FoldJob::poll() {
    if (!job_) return false;
    const BackgroundJob::Status s = job_->status();
    for (const std::string& line : s.newLines) log_(line);
    stage_ = s.stage;
    progress_ = s.total > 0 ? float(s.done) / float(s.total) : 0.0f;
    if (s.state == BackgroundJob::State::Running) return false;
    if (s.state == BackgroundJob::State::Failed) log_("fold failed: " + s.error);
    if (s.state == BackgroundJob::State::Cancelled) log_("fold cancelled: the previous results are unchanged");
    job_.reset();
    return true;
}

std::string FoldJob::label() const { return job_ ? "fold: " + (stage_.empty() ? std::string("loading") : stage_) : ""; }

}  // namespace foldvr::gui
