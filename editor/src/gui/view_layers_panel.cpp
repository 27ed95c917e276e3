// The View layers window (view_layers_panel.h).
#include "gui/view_layers_panel.h"

#include <imgui.h>

#include <algorithm>

#include "foldvr/render/scene_view_source.h"
#include "foldvr/runtime/errors.h"
#include "services/view_layers.h"

namespace foldvr::gui {

ViewLayersPanel::~ViewLayersPanel() = default;

const glm::dvec3* ViewLayersPanel::viewpoint() const {
    if (!baker_ || shownIndex_ < 0 || size_t(shownIndex_) >= baker_->viewpoints().size()) return nullptr;
    return &baker_->viewpoints()[size_t(shownIndex_)];
}

void ViewLayersPanel::inspect(const Scene& scene, const SceneGpu& gpu, const BakeParameters& parameters,
                              const SceneRenderer& renderer) {
    try {
        SceneViewSource source(gpu, renderer);
        const auto faces = services::viewLayerImages(*baker_, source, scene, parameters, size_t(index_));
        names_.clear();
        for (const services::NamedImage& layer : faces[0]) names_.push_back(layer.name);
        for (size_t f = 0; f < 6; ++f) {
            faces_[f].resize(faces[f].size());
            for (size_t l = 0; l < faces[f].size(); ++l) faces_[f][l].set(faces[f][l].image);
        }
        shownIndex_ = index_;
    } catch (const Error& e) {
        log_.warn(std::string("view layers: ") + e.what());
    }
}

void ViewLayersPanel::draw(const Project& project, const Scene& scene, const SceneGpu& gpu, const RawPolygonMesh& mesh,
                           bool meshValid, const SceneRenderer& renderer) {
    if (!ImGui::Begin("View layers")) {
        ImGui::End();
        return;
    }
    if (preparing_) {
        if (!preparing_->finished()) {
            const BackgroundJob::Status s = preparing_->status();
            ImGui::TextDisabled("building the viewpoints, atlas and geometric detail... %s", s.stage.c_str());
            ImGui::End();
            return;
        }
        const BackgroundJob::Status s = preparing_->status();
        preparing_.reset();
        if (s.state != BackgroundJob::State::Succeeded) {
            log_.warn("view layers: " + (s.error.empty() ? std::string("cancelled") : s.error));
            baker_.reset();
        }
    }
    if (!baker_) {
        ImGui::BeginDisabled(!meshValid);
        if (ImGui::Button("Prepare viewpoints")) {
            try {
                navmesh_ = std::make_unique<NavMesh>(NavMesh::fromRaw(mesh, project.navmesh));
                parameters_ = project.bake;
                preparing_ = std::make_unique<BackgroundJob>("view layers", [this, &scene](Context& context) {
                    baker_ = std::make_unique<FeatureBaker>(scene, *navmesh_, parameters_, context);
                });
            } catch (const Error& e) {
                log_.warn(std::string("view layers: ") + e.what());
            }
        }
        ImGui::EndDisabled();
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip(meshValid ? "the bake's viewpoints along the mesh, at the project's bake parameters"
                                        : "the navigation mesh has problems: fix them first (top view)");
        ImGui::End();
        return;
    }
    const int count = int(baker_->viewpoints().size());
    ImGui::SetNextItemWidth(160);
    ImGui::SliderInt("viewpoint", &index_, 0, std::max(0, count - 1));
    ImGui::SameLine();
    static const char* kFaces[6] = {"+X", "-X", "+Y (up)", "-Y (down)", "+Z", "-Z"};
    ImGui::SetNextItemWidth(100);
    ImGui::Combo("face", &face_, kFaces, 6);
    ImGui::SameLine();
    if (ImGui::Button("Inspect") || (shownIndex_ < 0 && count > 0)) inspect(scene, gpu, parameters_, renderer);
    if (shownIndex_ >= 0 && shownIndex_ != index_) {
        ImGui::SameLine();
        ImGui::TextDisabled("(showing %d)", shownIndex_);
    }
    if (shownIndex_ >= 0) {
        const glm::dvec3& p = baker_->viewpoints()[size_t(shownIndex_)];
        ImGui::Text("viewpoint %d of %d at (%.2f, %.2f, %.2f), %s", shownIndex_, count, p.x, p.y, p.z, kFaces[face_]);
        const float available = ImGui::GetContentRegionAvail().x;
        const float side = std::max(64.0f, std::floor(available / 4.0f) - ImGui::GetStyle().ItemSpacing.x);
        const auto& images = faces_[size_t(face_)];
        for (size_t l = 0; l < images.size(); ++l) {
            if (l % 4 != 0) ImGui::SameLine();
            ImGui::BeginGroup();
            images[l].draw(side);
            ImGui::TextUnformatted(names_[l].c_str());
            ImGui::EndGroup();
        }
    }
    ImGui::End();
}

}  // namespace foldvr::gui
