// The Layers window (layers_panel.h).
#include "gui/layers_panel.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include "foldvr/core/project/context.h"
#include "foldvr/runtime/errors.h"
#include "gui/top_view_panel.h"
#include "services/layer_image.h"

namespace foldvr::gui {
namespace {

constexpr int kOverlaySize = 1024;  // pixels, as the top view's background

bool sameView(const ViewTransform& a, const ViewTransform& b) { return a.view == b.view && a.projection == b.projection; }

}  // namespace

LayersPanel::LayersPanel(std::function<void(const std::string&)> log) : log_(std::move(log)) {}
LayersPanel::~LayersPanel() = default;

void LayersPanel::build(const Project& project, const Scene& scene, const TopViewCamera& top) {
    overlay_.clear();
    model_.clear();
    view_.reset();
    if (layer_ == 0) return;
    try {
        RecordingContext quiet;
        view_ = std::make_unique<services::LayerView>(project, scene, layer_ == 1 ? "f" : "g", std::nullopt, quiet);
        if (view_->stale()) log_("the feature map is stale (its inputs changed since the bake): showing it anyway");
        overlay_.set(view_->render(top.transform(), kOverlaySize, kOverlaySize).image);
    } catch (const Error& e) {
        log_(e.what());  // no bake yet, or one of another scene: the floor plan stays
        layer_ = 0;
        view_.reset();
    }
}

const ImageTexture& LayersPanel::model(const ViewTransform& view, int width, int height) {
    if (view_ && (!model_ || model_.width() != width || model_.height() != height || !sameView(view, modelView_))) {
        model_.set(view_->render(view, width, height).image);
        modelView_ = view;
    }
    return model_;
}

void LayersPanel::draw(const Project& project, const Scene& scene, const TopViewCamera& top, TopViewPanel& topView) {
    ImGui::Begin("Layers");
    const char* names[] = {"floor plan", "f: feature density", "g: geometric detail"};
    ImGui::SetNextItemWidth(180);
    if (ImGui::Combo("layer", &layer_, names, 3) || (reload_ && layer_ != 0)) build(project, scene, top);
    reload_ = false;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a baked layer over the top view and on the model (run Bake first)");
    if (view_) {
        ImGui::SetNextItemWidth(180);
        ImGui::SliderFloat("opacity", &opacity_, 0.0f, 1.0f, "%.2f");
        ImGui::Checkbox("on the model (3D viewport)", &onModel_);
        // The colour bar: viridis from lo (left) to hi (right).
        const float lo = view_->lo(), hi = view_->hi();
        const ImageRGBA8 bar = [&] {
            ImageFloat ramp(64, 1);
            for (int x = 0; x < 64; ++x) ramp.at(x, 0) = lo + (hi - lo) * float(x) / 63.0f;
            return colourise(ramp, lo, hi);
        }();
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        ImDrawList* list = ImGui::GetWindowDrawList();
        for (int x = 0; x < 64; ++x) {
            const std::uint8_t* c = bar.at(x, 0);
            list->AddRectFilled(ImVec2(origin.x + x * 3.0f, origin.y), ImVec2(origin.x + x * 3.0f + 3.0f, origin.y + 12),
                                IM_COL32(c[0], c[1], c[2], 255));
        }
        ImGui::Dummy(ImVec2(192, 14));
        ImGui::Text("%.3g .. %.3g%s", double(lo), double(hi), layer_ == 1 ? " (99th percentile)" : "");
    }
    ImGui::End();
    const glm::dvec2 lo = top.centre - top.size * 0.5, hi = top.centre + top.size * 0.5;
    topView.setOverlay(overlay_.name(), lo, hi, opacity_);
}

}  // namespace foldvr::gui
