// The folding view (folding_panel.h).
#include "gui/folding_panel.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include <glm/common.hpp>
#include <imgui.h>

#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/scene/plan_canvas.h"
#include "foldvr/runtime/errors.h"

namespace foldvr::gui {
namespace {

// FNV-1a over the mesh's numbers: tells the panel when the mesh was edited after it prepared the animation.
std::uint64_t fingerprint(const RawPolygonMesh& mesh) {
    std::uint64_t h = 1469598103934665603ull;
    const auto add = [&](const void* data, size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
    };
    for (const glm::dvec3& v : mesh.vertices) add(&v, sizeof v);
    for (const auto& f : mesh.faces) add(f.data(), f.size() * sizeof(int));
    return h;
}

ImU32 toImGui(Rgba c) { return IM_COL32(c.r, c.g, c.b, c.a); }

// Angle change to colour: grey-blue at 0, through yellow, to red at 45 degrees and beyond.
ImU32 angleColour(double degrees) {
    const float t = float(std::clamp(degrees / 45.0, 0.0, 1.0));
    const float r = 90 + 165 * std::min(1.0f, 2 * t), g = 110 + 110 * std::min(1.0f, 2 * t) - 180 * std::max(0.0f, 2 * t - 1);
    const float b = 160 * (1 - t);
    return IM_COL32(int(r), int(std::max(0.0f, g)), int(b), 220);
}

}  // namespace

void FoldingPanel::prepare(const RawPolygonMesh& raw, const Project& project) {
    animation_.reset();
    ++generation_;
    try {
        const NavMesh navmesh = NavMesh::fromRaw(raw, project.navmesh);
        MassSpringSystem system = buildMassSpringSystem(navmesh);
        levels_.assign(system.massCount(), 0);
        levelSource_ = "levels 0: no folding stored (run Fold for the sensitivity)";
        try {
            std::vector<double> sensitivity;
            loadFolding(DerivedResults(project).folder(), navmesh, &sensitivity);
            levels_ = sensitivityLevels(sensitivity);
            levelSource_ = "levels from the stored folding's sensitivity";
        } catch (const Error&) {
            // No stored folding, or one of another mesh: fold without levels (said above).
        }
        if (!featureGuidance_) {
            std::fill(levels_.begin(), levels_.end(), 0);
            levelSource_ = "levels 0: without feature guidance";
        }
        system.levels = levels_;
        animation_ = std::make_unique<FoldAnimation>(std::move(system), project.space, project.fold, kFoldStiffness);
        preparedMesh_ = fingerprint(raw);
    } catch (const Error& e) {
        log_(std::string("folding view: ") + e.what());
    }
}

void FoldingPanel::draw(const RawPolygonMesh& mesh, bool meshValid, const Project& project) {
    ImGui::Begin("Folding");
    if (!meshValid) {
        ImGui::TextWrapped("Folding needs a valid navigation mesh (fix the faces drawn in red).");
        ImGui::End();
        return;
    }
    const bool stale = animation_ && fingerprint(mesh) != preparedMesh_;
    // Controls: feature guidance, run / pause / step / reset. The steps are the minimiser's iterates, the same for
    // every stiffness (docs/method.md "Step 2 solved directly"), so there is no k to choose.
    if (ImGui::Checkbox("feature guidance", &featureGuidance_)) animation_.reset();
    if (!animation_) prepare(mesh, project);
    if (!animation_) {
        ImGui::End();
        return;
    }
    const FoldSnapshot s = animation_->snapshot();
    if (ImGui::Button(s.running ? "Pause" : "Run")) s.running ? animation_->pause() : animation_->run();
    ImGui::SameLine();
    if (ImGui::Button("Step")) animation_->step();
    ImGui::SameLine();
    if (ImGui::Button("Reset")) prepare(mesh, project);
    if (stale) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "mesh edited: Reset folds the new one");
    }
    ImGui::Text("step %zu  energy %.4g J  avg angle change %.2f deg", s.iterations, s.energy, s.averageAngleChange);
    if (s.finished) ImGui::TextWrapped("%s", s.converged ? "equilibrium inside P" : s.problem.c_str());
    ImGui::TextDisabled("%s", levelSource_.c_str());
    const float plotWidth = (ImGui::GetContentRegionAvail().x - 8) * 0.5f;
    ImGui::PlotLines("##energy", s.energyHistory.data(), int(s.energyHistory.size()), 0, "energy", FLT_MAX, FLT_MAX,
                     ImVec2(plotWidth, 50));
    ImGui::SameLine();
    ImGui::PlotLines("##angle", s.angleHistory.data(), int(s.angleHistory.size()), 0, "avg angle change", FLT_MAX,
                     FLT_MAX, ImVec2(plotWidth, 50));
    drawCanvas(s, project.space);
    ImGui::End();
}

void FoldingPanel::drawCanvas(const FoldSnapshot& s, const PhysicalSpace& space) {
    const ImVec2 origin = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
    if (avail.x < 32 || avail.y < 32) return;
    CanvasKey key;
    key.add(generation_).add(s.iterations).add(avail.x).add(avail.y).add(space.width).add(space.depth).add(space.centre);
    key.add(space.rotationDegrees);
    canvas_.draw(ImGui::GetWindowDrawList(), origin, avail, key.value(), [&](ImDrawList& canvas) {
        ImDrawList* list = &canvas;
        list->AddRectFilled(origin, ImVec2(origin.x + avail.x, origin.y + avail.y), IM_COL32(24, 24, 28, 255));
        // Frame P and the masses together, +X right and +Z down like the top view.
        glm::dvec2 lo(1e300), hi(-1e300);
        for (const glm::dvec2& c : space.corners()) lo = glm::min(lo, c), hi = glm::max(hi, c);
        for (const glm::dvec2& p : s.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        const double scale = std::min((avail.x - 16) / (hi.x - lo.x), (avail.y - 16) / (hi.y - lo.y));
        const auto screen = [&](glm::dvec2 p) {
            return ImVec2(origin.x + 8 + float((p.x - lo.x) * scale), origin.y + 8 + float((p.y - lo.y) * scale));
        };
        const auto corners = space.corners();
        for (size_t i = 0; i < 4; ++i) list->AddLine(screen(corners[i]), screen(corners[(i + 1) % 4]), IM_COL32(255, 255, 255, 255), 2.0f);
        const MassSpringSystem& system = animation_->system();
        for (const auto& spring : system.springs) {
            const double change = 0.5 * (s.massAngleChange[size_t(spring[0])] + s.massAngleChange[size_t(spring[1])]);
            list->AddLine(screen(s.positions[size_t(spring[0])]), screen(s.positions[size_t(spring[1])]), angleColour(change));
        }
        for (size_t m = 0; m < s.positions.size(); ++m)
            list->AddCircleFilled(screen(s.positions[m]), 2.0f, toImGui(levelColour(levels_[m])));
    });
    ImGui::Dummy(avail);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("masses: sensitivity level (blue 0 .. red 3); springs: angle change (grey 0 .. red 45+ deg)");
}

}  // namespace foldvr::gui
