// The background bake and fold (stage_jobs.h).
#include "gui/stage_jobs.h"

#include <cstdio>

#include <imgui.h>

#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/render/headless_view_source.h"

namespace foldvr::gui {

void StageJobs::start(const std::string& name, std::function<void(Context&)> work) {
    if (job_) return;
    job_ = std::make_unique<BackgroundJob>(name, std::move(work));
    stage_.clear();
    progress_ = 0.0f;
}

void StageJobs::startBake(const Project& project) {
    const Project copy = project;  // the worker bakes what was saved, whatever the UI edits meanwhile
    start("bake", [copy](Context& context) {
        // On its own EGL context: the window's context stays with the UI thread.
        const BakeStageResult result = bakeProject(copy, headlessBake(false), context);
        char line[512];
        std::snprintf(line, sizeof line, "%s in %.1f s: %s", describeBake(result).c_str(), result.seconds, result.mapPath.c_str());
        context.info(line);
    });
}

void StageJobs::startFold(const Project& project) {
    const Project copy = project;
    start("fold", [copy](Context& context) {
        const FoldStageResult result = foldProject(copy, FoldOptions{}, context);
        const FoldRun& run = result.chosen();
        char line[256];
        std::snprintf(line, sizeof line, "%s: avg angle change %.2f deg with FG, %.2f without; solver %.1f s",
                      run.report.fitted ? "fitted and saved" : "did not fit", run.distortion.all.average,
                      result.withoutGuidance.distortion.all.average, result.withGuidance.solverSeconds);
        context.info(line);
        if (!run.report.fitted) context.warn(run.report.problem);
    });
}

void StageJobs::drawControls(const Project& project, bool unsaved) {
    if (job_) {
        if (ImGui::Button(("Cancel " + job_->name()).c_str())) job_->cancel();
        return;
    }
    const char* why = "save first: the stages read the project and mesh as saved";
    ImGui::BeginDisabled(unsaved);
    if (ImGui::Button("Bake")) startBake(project);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", unsaved ? why : "Step 1, the feature map, in the background (as foldvr bake: a weight change only recombines f)");
    ImGui::SameLine();
    if (ImGui::Button("Fold")) startFold(project);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", unsaved ? why : "Step 2 with and without feature guidance, in the background (as foldvr fold)");
    ImGui::EndDisabled();
}

bool StageJobs::poll() {
    if (!job_) return false;
    const BackgroundJob::Status s = job_->status();
    for (const std::string& line : s.newLines) log_(line);
    stage_ = s.stage;
    progress_ = s.total > 0 ? float(s.done) / float(s.total) : 0.0f;
    if (s.state == BackgroundJob::State::Running) return false;
    const std::string name = job_->name();
    if (s.state == BackgroundJob::State::Failed) log_(name + " failed: " + s.error);
    if (s.state == BackgroundJob::State::Cancelled) log_(name + " cancelled: the previous results are unchanged");
    job_.reset();
    return true;
}

std::string StageJobs::label() const {
    return job_ ? job_->name() + ": " + (stage_.empty() ? std::string("loading") : stage_) : "";
}

}  // namespace foldvr::gui
