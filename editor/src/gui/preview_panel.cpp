// The Preview window (preview_panel.h).
#include "gui/preview_panel.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "foldvr/runtime/errors.h"
#include "services/redirection_session.h"
#include "services/visitor_images.h"

namespace foldvr::gui {
namespace {

constexpr double kTurnDegreesPerSecond = 90.0;  // arrow keys: a quarter turn a second, as desktop walkers do
constexpr float kDragDegreesPerPixel = 0.3f;    // as the 3D viewport's orbit

// Where the redirected frame departs from the conventional one: their colour difference (0..1) as viridis, blended
// over the redirected frame; pixels that agree keep the frame's colour.
ImageRGBA8 differenceOverlay(const ImageRGBA8& conventional, const ImageRGBA8& redirected) {
    ImageFloat difference(redirected.width, redirected.height);
    for (int y = 0; y < redirected.height; ++y)
        for (int x = 0; x < redirected.width; ++x) {
            const std::uint8_t *a = conventional.at(x, y), *b = redirected.at(x, y);
            difference.at(x, y) = float(std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2])) / (3.0f * 255.0f);
        }
    ImageRGBA8 heat = colourise(difference, 0.0f, 0.5f);
    for (int y = 0; y < heat.height; ++y)
        for (int x = 0; x < heat.width; ++x) {
            std::uint8_t* h = heat.at(x, y);
            const std::uint8_t* b = redirected.at(x, y);
            const float w = std::min(1.0f, difference.at(x, y) * 4.0f);
            for (int c = 0; c < 3; ++c) h[c] = std::uint8_t(std::lround(w * h[c] + (1.0f - w) * b[c]));
            h[3] = 255;
        }
    return heat;
}

double millisecondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

PreviewPanel::PreviewPanel(Context& log) : log_(log) {}
PreviewPanel::~PreviewPanel() = default;

const PreviewPose* PreviewPanel::pose() const { return walk_ ? &walk_->pose() : nullptr; }

void PreviewPanel::start(const Project& project) {
    const std::string file = project.file;
    loaded_.reset();
    loadStart_ = std::chrono::steady_clock::now();
    loading_ = std::make_unique<BackgroundJob>("preview", [this, file](Context& context) {
        loaded_ = std::make_unique<services::RedirectionSession>(file, context, services::RedirectionSession::Gl::Later,
                                                                 services::RedirectionSession::Mapped::Later);
    });
}

void PreviewPanel::finishLoading() {
    const BackgroundJob::Status status = loading_->status();
    for (const std::string& line : status.newLines) log_.info(line);
    loading_.reset();  // joins the worker: loaded_ is complete
    if (status.state != BackgroundJob::State::Succeeded) {
        if (status.state == BackgroundJob::State::Failed) log_.warn("preview: " + status.error);  // names the command to run
        loaded_.reset();
        return;
    }
    try {
        session_ = std::move(loaded_);
        session_->attachToCurrentContext();
        // The rigid view until the mapped scene is in (it needs none of it); the project's view after.
        projectRigidView_ = session_->settings().render.rigidView;
        session_->setRigidView(true);
        mapped_.reset();
        services::RedirectionSession* session = session_.get();
        mapping_ = std::make_unique<BackgroundJob>("mapped view", [this, session](Context& context) {
            mapped_ = std::make_unique<RedirectedScene>(session->buildRedirectedScene(context));
        });
        walk_ = std::make_unique<PreviewWalk>(session_->navmesh().quadMesh(), session_->map(), 0);
        path_ = walkPath(session_->navmesh(), session_->map(), coveringPath(session_->navmesh()), session_->settings().walk.speed,
                         session_->settings().walk.frameRate);
        playTime_ = 0.0;
        playing_ = false;
        stale_ = true;
        char line[96];
        std::snprintf(line, sizeof line, "preview: the folded scene loaded in %.1f s",
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - loadStart_).count());
        log_.info(line);
    } catch (const Error& e) {
        log_.warn(std::string("preview: ") + e.what());
        stop();
    }
}

void PreviewPanel::finishMapping() {
    const BackgroundJob::Status status = mapping_->status();
    for (const std::string& line : status.newLines) log_.info(line);
    mapping_.reset();  // joins the worker: mapped_ is complete
    if (status.state != BackgroundJob::State::Succeeded) {
        // The rigid view goes on; the mapped view stays unavailable in this preview.
        if (status.state == BackgroundJob::State::Failed) log_.warn("preview, mapped view: " + status.error);
        mapped_.reset();
        return;
    }
    session_->setRedirectedScene(std::move(*mapped_));
    mapped_.reset();
    session_->setRigidView(projectRigidView_);
    stale_ = true;
    char line[96];
    std::snprintf(line, sizeof line, "preview: the mapped view is ready, %.1f s after the start",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - loadStart_).count());
    log_.info(line);
}

void PreviewPanel::stop() {
    mapping_.reset();  // cancels and joins: it reads session_
    mapped_.reset();
    walk_.reset();
    session_.reset();
    conventional_.clear();
    redirected_.clear();
    plan_.clear();
    playing_ = false;
}

bool PreviewPanel::visitorOverlay() const { return overlay_ == Overlay::Visitor && session_->hasRedirectedScene(); }

bool PreviewPanel::handleInput() {
    const ImGuiIO& io = ImGui::GetIO();
    if (playing_ && !path_.empty()) {
        playTime_ += double(io.DeltaTime);
        const size_t i = size_t(playTime_ * session_->settings().walk.frameRate);
        if (i >= path_.size()) {
            playing_ = false;
            return false;
        }
        walk_->place(path_[i].physicalPosition, path_[i].physicalYawDegrees);
        return true;
    }
    if (!ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows) || io.WantTextInput) return false;
    const double dt = double(io.DeltaTime), speed = session_->settings().walk.speed * (io.KeyShift ? 2.0 : 1.0);
    double forward = 0.0, right = 0.0, turn = 0.0;
    if (ImGui::IsKeyDown(GLFW_KEY_W)) forward += speed * dt;
    if (ImGui::IsKeyDown(GLFW_KEY_S)) forward -= speed * dt;
    if (ImGui::IsKeyDown(GLFW_KEY_D)) right += speed * dt;
    if (ImGui::IsKeyDown(GLFW_KEY_A)) right -= speed * dt;
    if (ImGui::IsKeyDown(GLFW_KEY_LEFT)) turn += kTurnDegreesPerSecond * dt;
    if (ImGui::IsKeyDown(GLFW_KEY_RIGHT)) turn -= kTurnDegreesPerSecond * dt;
    if (forward == 0.0 && right == 0.0 && turn == 0.0) return false;
    walk_->step(forward, right, turn);
    return true;
}

void PreviewPanel::render(bool moving) {
    // Half resolution while the user walks: llvmpipe draws a quarter of the pixels, so the walk stays fluid.
    const int width = std::max(64, int(viewWidth_) / (moving ? 2 : 1)), height = std::max(48, width * 3 / 4);
    const PreviewPose& p = walk_->pose();
    if (visitorOverlay()) {
        // The three renders the metrics compare (conventional, drawn, redirected), as walk and evaluate score them.
        WalkFrame f;
        f.virtualPosition = p.virtualPosition;
        f.virtualYawDegrees = p.virtualYawDegrees;
        f.physicalPosition = p.physical;
        f.physicalYawDegrees = p.physicalYawDegrees;
        f.quad = p.quad;
        f.walking = p.walking;
        services::RedirectionSession::VisitorFrames views;
        visitorScore_ = session_->scoreVisitor(f, width, height, &views);
        const double fog = session_->settings().render.fogGrey;
        conventional_.set(services::overFog(views.conventional.colour, fog));
        redirected_.set(services::visitorMarksImage(*session_, views));
        plan_.set(session_->topViews(p.virtualPosition, p.physical, 180));
        return;
    }
    auto t = std::chrono::steady_clock::now();
    const RenderedFrame conventional = session_->conventional(p.virtualPosition, p.virtualYawDegrees, width, height);
    const double conventionalMs = millisecondsSince(t);
    t = std::chrono::steady_clock::now();
    const RenderedFrame redirected =
        session_->redirected(p.physical, p.physicalYawDegrees, p.quad, p.virtualPosition, p.virtualYawDegrees, p.walking, refinement_, width, height);
    const double redirectedMs = millisecondsSince(t);
    if (!moving) timing_ = {conventionalMs, redirectedMs, width, height};
    conventional_.set(conventional.colour);
    // Over the fog colour, as a headset shows empty pixels (and as walk's frames do).
    const ImageRGBA8 shown = services::overFog(redirected.colour, session_->settings().render.fogGrey);
    redirected_.set(overlay_ == Overlay::Difference ? differenceOverlay(conventional.colour, shown) : shown);
    plan_.set(session_->topViews(p.virtualPosition, p.physical, 180));
}

void PreviewPanel::draw(const Project& project, bool unsaved) {
    if (!ImGui::Begin("Preview")) {
        ImGui::End();
        return;
    }
    if (loading_) {
        if (loading_->finished()) finishLoading();
        else {
            ImGui::TextDisabled("loading the folded scene...");
            ImGui::SameLine();
            if (ImGui::Button("Cancel")) loading_->cancel();
            ImGui::End();
            return;
        }
    }
    if (!session_) {
        ImGui::BeginDisabled(unsaved);
        if (ImGui::Button("Start preview")) start(project);
        ImGui::EndDisabled();
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip(unsaved ? "save first: the preview reads the project as saved"
                                      : "walk the folded scene: needs a fresh bake and fold");
        ImGui::End();
        return;
    }
    if (mapping_ && mapping_->finished()) finishMapping();
    if (ImGui::Button("Stop")) {
        stop();
        ImGui::End();
        return;
    }
    ImGui::SameLine();
    if (ImGui::Button(playing_ ? "Pause" : "Play")) {
        playing_ = !playing_;
        // The path goes on from where it stopped, not from where the keys took the user since: a jump, not a step.
        if (playing_) walk_->forgetSteps();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("walk the covering path at the project's walking speed");
    ImGui::SameLine();
    const bool mappedReady = session_->hasRedirectedScene();
    bool rigid = session_->settings().render.rigidView;
    ImGui::BeginDisabled(!mappedReady);  // the mapped view and the visitor overlay wait for the redirected scene
    if (ImGui::Checkbox("rigid view", &rigid)) session_->setRigidView(rigid), stale_ = true;
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip(mappedReady ? "on: the scene as it is from the tracked pose, turned by the folding (docs/method.md \"The rigid view\");\n"
                                        "off: mapped into the room. For this preview only: the project's render.rigid_view decides the package"
                                      : "the mapped view is still being built: the rigid view meanwhile");
    ImGui::SameLine();
    ImGui::BeginDisabled(rigid);  // nothing is mapped in the rigid view
    stale_ |= ImGui::Checkbox("refinement", &refinement_);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::SetNextItemWidth(150);
    int overlay = int(overlay_);
    if (ImGui::Combo("overlay", &overlay, "none\0colour difference\0holes and ghosts\0")) overlay_ = Overlay(overlay), stale_ = true;
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("colour difference: where the redirected view differs from the conventional one\n"
                          "holes and ghosts: holes red, ghosts magenta, cut off by the draw radius blue, faded by the fog amber,\n"
                          "thrown across the view cyan "
                          "(as walk and evaluate count them)");
    ImGui::EndDisabled();
    if (mapping_) {
        const BackgroundJob::Status status = mapping_->status();
        for (const std::string& line : status.newLines) log_.info(line);
        ImGui::SameLine();
        ImGui::TextDisabled("building the mapped view: %s %zu/%zu", status.stage.c_str(), status.done, status.total);
    }
    const float available = ImGui::GetContentRegionAvail().x;
    const float width = std::max(64.0f, std::floor((available - ImGui::GetStyle().ItemSpacing.x) * 0.5f));
    if (std::abs(width - viewWidth_) >= 1.0f) viewWidth_ = width, stale_ = true;
    bool moving = handleInput();
    const ImVec2 viewsOrigin = ImGui::GetCursorScreenPos();
    if (ImGui::IsMouseHoveringRect(viewsOrigin, ImVec2(viewsOrigin.x + available, viewsOrigin.y + viewWidth_ * 0.75f)) &&
        ImGui::IsMouseDragging(ImGuiMouseButton_Left) && ImGui::IsWindowFocused()) {
        walk_->step(0.0, 0.0, -double(ImGui::GetIO().MouseDelta.x * kDragDegreesPerPixel));
        moving = true;
    }
    // A full-resolution frame once the user stops.
    if (moving || stale_ || wasMoving_) {
        try {
            render(moving);
        } catch (const Error& e) {
            log_.warn(std::string("preview: ") + e.what());
            stop();
            ImGui::End();
            return;
        }
        stale_ = false;
    }
    wasMoving_ = moving;
    const float shown = viewWidth_;
    const ImVec2 labelAt = ImGui::GetCursorPos();
    conventional_.draw(shown);
    ImGui::SameLine();
    redirected_.draw(shown);
    ImGui::SetCursorPos(ImVec2(labelAt.x + 4, labelAt.y + 2));
    ImGui::TextColored(ImVec4(1, 1, 1, 0.9f), "conventional");
    ImGui::SetCursorPos(ImVec2(labelAt.x + shown + ImGui::GetStyle().ItemSpacing.x + 4, labelAt.y + 2));
    ImGui::TextColored(ImVec4(1, 1, 1, 0.9f), "%s",
                       overlay_ == Overlay::Difference ? "redirected, difference"
                       : visitorOverlay()              ? "redirected: holes red, ghosts magenta, cut-off blue, faded amber, displaced cyan"
                                                       : "redirected");
    ImGui::SetCursorPos(ImVec2(labelAt.x, labelAt.y + shown * 0.75f + ImGui::GetStyle().ItemSpacing.y));
    const PreviewPose& p = walk_->pose();
    ImGui::Text("physical (%.2f, %.2f) %.0f deg   virtual (%.2f, %.2f) %.0f deg   quad %d", p.physical.x, p.physical.y,
                p.physicalYawDegrees, p.virtualPosition.x, p.virtualPosition.y, p.virtualYawDegrees, p.quad);
    if (visitorOverlay()) {
        // A frame past the walk's worst-frame goal (holes 5 %, ghosts 1 %: visitorGoalMisses) is flagged where the
        // designer looks, with what usually causes it (docs/evaluation.md "Where the holes come from").
        const bool missed = visitorScore_.holes >= 0.05 || visitorScore_.ghosts >= 0.01;
        const ImVec4 colour = missed ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : ImGui::GetStyleColorVec4(ImGuiCol_Text);
        ImGui::TextColored(colour,
                           "holes %.1f %%, ghosts %.1f %%, cut-off %.1f %%, faded %.1f %%, displaced %.1f %%, SSIM %.3f "
                           "(goal: holes 0, ghosts under 1 %%)",
                           100 * visitorScore_.holes, 100 * visitorScore_.ghosts, 100 * visitorScore_.cutOff, 100 * visitorScore_.faded,
                           100 * visitorScore_.displaced, visitorScore_.ssim);
        if (missed)
            ImGui::TextColored(colour, "this view misses the goal: where M' turns tighter than the walls' distance from M (open halls, "
                                       "walls beside wide paths), the map carries them away; narrower paths nearer the walls or a "
                                       "larger room help");
    }
    ImGui::TextDisabled("%dx%d: conventional %.0f ms, redirected %.0f ms   W/S/A/D walk, arrows or drag turn",
                        timing_.width, timing_.height, timing_.conventionalMs, timing_.redirectedMs);
    if (plan_) plan_.draw(std::min(available, float(plan_.width())));
    ImGui::End();
}

}  // namespace foldvr::gui
