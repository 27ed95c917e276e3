// The Layers window (layers_panel.h).
#include "gui/layers_panel.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include "cli/layer_image.h"
#include "foldvr/context.h"
#include "foldvr/errors.h"
#include "gui/top_view_panel.h"

namespace foldvr::gui {
namespace {

constexpr int kOverlaySize = 1024;  // pixels, as the top view's background

}  // namespace

void LayersPanel::build(const Project& project, const Scene& scene, const TopViewCamera& top) {
    texture_.reset();
    try {
        RecordingContext quiet;
        const cli::LayerImage layer =
            cli::renderLayerImage(project, scene, layer_ == 1 ? "f" : "g", std::nullopt, top.transform(), kOverlaySize, kOverlaySize, quiet);
        if (layer.stale) log_("the feature map is stale (its inputs changed since the bake): showing it anyway");
        unsigned name = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &name);
        texture_ = gl::Texture(name);
        glTextureStorage2D(name, 1, GL_RGBA8, layer.image.width, layer.image.height);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage2D(name, 0, 0, 0, layer.image.width, layer.image.height, GL_RGBA, GL_UNSIGNED_BYTE,
                            layer.image.at(0, 0));
        glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        lo_ = layer.lo;
        hi_ = layer.hi;
    } catch (const Error& e) {
        log_(e.what());  // no bake yet, or one of another scene: the floor plan stays
        layer_ = 0;
    }
}

void LayersPanel::draw(const Project& project, const Scene& scene, const TopViewCamera& top, TopViewPanel& topView) {
    ImGui::Begin("Layers");
    const char* names[] = {"floor plan", "f: feature density", "g: geometric detail"};
    ImGui::SetNextItemWidth(180);
    if (ImGui::Combo("layer", &layer_, names, 3)) {
        if (layer_ == 0) texture_.reset();
        else build(project, scene, top);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a baked layer over the top view (run Bake first)");
    if (texture_) {
        ImGui::SetNextItemWidth(180);
        ImGui::SliderFloat("opacity", &opacity_, 0.0f, 1.0f, "%.2f");
        // The colour bar: viridis from lo (left) to hi (right).
        const ImageRGBA8 bar = [&] {
            ImageFloat ramp(64, 1);
            for (int x = 0; x < 64; ++x) ramp.at(x, 0) = lo_ + (hi_ - lo_) * float(x) / 63.0f;
            return colourise(ramp, lo_, hi_);
        }();
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        ImDrawList* list = ImGui::GetWindowDrawList();
        for (int x = 0; x < 64; ++x) {
            const std::uint8_t* c = bar.at(x, 0);
            list->AddRectFilled(ImVec2(origin.x + x * 3.0f, origin.y), ImVec2(origin.x + x * 3.0f + 3.0f, origin.y + 12),
                                IM_COL32(c[0], c[1], c[2], 255));
        }
        ImGui::Dummy(ImVec2(192, 14));
        ImGui::Text("%.3g .. %.3g", double(lo_), double(hi_));
    }
    ImGui::End();
    const glm::dvec2 lo = top.centre - top.size * 0.5, hi = top.centre + top.size * 0.5;
    topView.setOverlay(texture_ ? texture_.get() : 0u, lo, hi, opacity_);
}

}  // namespace foldvr::gui
