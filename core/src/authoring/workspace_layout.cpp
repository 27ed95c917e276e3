// The editor's tiled workspace (workspace_layout.h).
#include "foldvr/core/authoring/workspace_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "foldvr/core/project/atomic_file.h"

namespace foldvr {
namespace {

namespace fs = std::filesystem;

float finiteOr(float v, float fallback) { return std::isfinite(v) ? v : fallback; }

// The first of two lengths sharing `total` (a gap between them already taken off): `fraction` of `reference`,
// kept at least `minimum` on both sides while the total allows; below that, shared in proportion.
float firstLength(float total, float fraction, float reference, float minimum) {
    total = std::max(0.0f, total);
    const float wanted = finiteOr(fraction, 0.5f) * reference;
    if (total < 2.0f * minimum) return total * std::clamp(finiteOr(fraction, 0.5f), 0.0f, 1.0f);
    return std::clamp(wanted, minimum, total - minimum);
}

struct Columns {
    float left, middle, right;
};

// Three columns and two gaps across `width`: left and right as asked, the middle at least `minimum` wide.
Columns columns(float width, const WorkspaceSplits& s) {
    const float available = std::max(0.0f, width - 2.0f * kWorkspaceGap);
    const float m = kWorkspaceMinimum;
    if (available < 3.0f * m) {
        const float l = std::clamp(finiteOr(s.leftWidth, 0.258f), 0.05f, 0.9f), r = std::clamp(finiteOr(s.rightWidth, 0.45f), 0.05f, 0.9f);
        const float sum = l + r + std::max(0.1f, 1.0f - l - r);
        return {available * l / sum, available * std::max(0.1f, 1.0f - l - r) / sum, available * r / sum};
    }
    const float left = std::clamp(finiteOr(s.leftWidth, 0.258f) * width, m, available - 2.0f * m);
    const float right = std::clamp(finiteOr(s.rightWidth, 0.45f) * width, m, available - left - m);
    return {left, available - left - right, right};
}

}  // namespace

WorkspaceTiles layOutWorkspace(float width, float height, float top, float bottom, const WorkspaceSplits& s) {
    WorkspaceTiles t;
    const float y0 = top, h = std::max(0.0f, height - top - bottom), g = kWorkspaceGap;
    const float rowsTotal = std::max(0.0f, h - g);
    const auto leftColumn = [&](float left) {
        const float project = firstLength(rowsTotal, s.projectHeight, h, kWorkspaceMinimum);
        t.project = {0, y0, left, project};
        t.parameters = {0, y0 + project + g, left, rowsTotal - project};
    };
    if (s.previewLarge) {
        const float left = firstLength(std::max(0.0f, width - g), s.leftWidth, width, kWorkspaceMinimum);
        leftColumn(left);
        const float x = left + g, w = std::max(0.0f, width - x), tabs = std::min(kWorkspaceDockTabs, h);
        t.dockTabs = {x, y0, w, tabs};
        t.dock = {x, y0 + tabs, w, h - tabs};
        t.viewportShown = t.rightColumnShown = false;
        return t;
    }
    const Columns c = columns(width, s);
    leftColumn(c.left);
    const float mx = c.left + g, rx = mx + c.middle + g;
    const float topView = firstLength(rowsTotal, s.topViewHeight, h, kWorkspaceMinimum);
    t.topView = {rx, y0, c.right, topView};
    t.layers = {rx, y0 + topView + g, c.right, rowsTotal - topView};
    // The dock's share counts from the bottom; its tabs sit on top of it.
    const float viewport = rowsTotal - firstLength(rowsTotal, s.dockHeight, h, kWorkspaceMinimum + kWorkspaceDockTabs);
    const float dockY = y0 + viewport + g, dockH = rowsTotal - viewport, tabs = std::min(kWorkspaceDockTabs, dockH);
    t.viewport = {mx, y0, c.middle, viewport};
    t.dockTabs = {mx, dockY, c.middle, tabs};
    t.dock = {mx, dockY + tabs, c.middle, dockH - tabs};
    return t;
}

WorkspaceSplits clampedSplits(WorkspaceSplits s, float width, float height) {
    if (!(width > 0.0f) || !(height > 0.0f)) return s;
    const WorkspaceTiles t = layOutWorkspace(width, height, 0.0f, 0.0f, s);
    s.leftWidth = t.project.width / width;
    s.projectHeight = t.project.height / height;
    if (t.rightColumnShown) {
        s.rightWidth = t.topView.width / width;
        s.topViewHeight = t.topView.height / height;
        s.dockHeight = (t.dockTabs.height + t.dock.height) / height;
    }
    return s;
}

std::string defaultWorkspaceStorePath() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return (fs::path(xdg) / "foldvr" / "workspace.json").string();
    if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".config" / "foldvr" / "workspace.json").string();
    return "";
}

WorkspaceSplits loadWorkspaceSplits(const std::string& path, std::string& problem) {
    problem.clear();
    WorkspaceSplits s;
    std::error_code ec;
    if (path.empty() || !fs::exists(path, ec)) return s;
    try {
        const nlohmann::json j = nlohmann::json::parse(readWholeFile(path));
        if (j.at("format") != "foldvr-workspace") throw std::runtime_error("not a FoldVR workspace file");
        WorkspaceSplits read;
        const auto fraction = [&](const char* key, float& out) {
            const double v = j.at(key).get<double>();
            if (!(v > 0.0 && v < 1.0)) throw std::runtime_error(std::string(key) + " is not a fraction between 0 and 1");
            out = float(v);
        };
        fraction("left_width", read.leftWidth);
        fraction("project_height", read.projectHeight);
        fraction("right_width", read.rightWidth);
        fraction("top_view_height", read.topViewHeight);
        fraction("dock_height", read.dockHeight);
        read.previewLarge = j.at("preview_large").get<bool>();
        return read;
    } catch (const std::exception& e) {
        problem = path + ": the workspace layout is unreadable, using the default one (" + e.what() + ")";
        return WorkspaceSplits{};
    }
}

std::string saveWorkspaceSplits(const std::string& path, const WorkspaceSplits& s) {
    if (path.empty()) return "";
    try {
        std::error_code ec;
        fs::create_directories(fs::path(path).parent_path(), ec);
        const nlohmann::ordered_json j = {{"format", "foldvr-workspace"}, {"version", 1},
                                          {"left_width", s.leftWidth}, {"project_height", s.projectHeight},
                                          {"right_width", s.rightWidth}, {"top_view_height", s.topViewHeight},
                                          {"dock_height", s.dockHeight}, {"preview_large", s.previewLarge}};
        writeFileAtomically(path, j.dump(2) + "\n");
        return "";
    } catch (const std::exception& e) {
        return path + ": could not save the workspace layout (" + e.what() + ")";
    }
}

}  // namespace foldvr
