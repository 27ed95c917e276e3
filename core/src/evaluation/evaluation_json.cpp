// metrics.json and the batch comparison (evaluation.h). Keys are documented in docs/formats.md; every number is a
// plain function of the inputs (no times, no paths), so the same inputs give the same bytes.
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "foldvr/core/evaluation/evaluation.h"
#include "foldvr/core/evaluation/evaluation_methods.h"

namespace foldvr {
namespace {

using nlohmann::ordered_json;

// JSON has no infinity: a non-finite value (a degenerate triangle everywhere) is written as null.
ordered_json number(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

ordered_json table1(const RunMetrics& m) {
    return {{"angle_change_avg_deg", number(m.path.all.average)},
            {"angle_change_max_deg", number(m.path.all.maximum)},
            {"high_sensitivity_angle_change_avg_deg", number(m.path.highSensitivity.average)},
            {"high_sensitivity_angle_change_max_deg", number(m.path.highSensitivity.maximum)}};
}
ordered_json table2(const RunMetrics& m) {
    return {{"delta_g_avg", number(m.deltaG.all.average)},
            {"delta_g_max", number(m.deltaG.all.maximum)},
            {"high_detail_delta_g_avg", number(m.deltaG.highDetail.average)},
            {"high_detail_delta_g_max", number(m.deltaG.highDetail.maximum)}};
}
ordered_json table4(const RunMetrics& m) {
    return {{"delta_n_avg", number(m.deltaN.average)}, {"delta_n_max", number(m.deltaN.maximum)}};
}
ordered_json table5(const RunMetrics& m) {
    return {{"delta_v_avg", number(m.deltaV.refinedAverage)},
            {"delta_v_max", number(m.deltaV.refinedMaximum)},
            {"delta_v_no_refinement_avg", number(m.deltaV.globalAverage)},
            {"delta_v_no_refinement_max", number(m.deltaV.globalMaximum)},
            {"delta_v_median", number(m.deltaV.refinedMedian)},
            {"delta_v_no_refinement_median", number(m.deltaV.globalMedian)},
            {"stretch_v_median", number(m.deltaV.refinedStretchMedian)},
            {"stretch_v_no_refinement_median", number(m.deltaV.globalStretchMedian)},
            {"stretch_v_one_region_median", number(m.deltaV.refinedStretchMedianOneRegion)},
            {"stretch_v_one_region_no_refinement_median", number(m.deltaV.globalStretchMedianOneRegion)},
            {"one_region_fraction", number(m.deltaV.oneRegionFraction)}};
}
ordered_json walking(const RunMetrics& m) {
    return {{"translation_gain_mean", number(m.path.gainMean)},
            {"translation_gain_min", number(m.path.gainMin)},
            {"translation_gain_max", number(m.path.gainMax)},
            {"translation_gain_inside_thresholds", number(m.path.gainInsideThresholds)},
            {"crumpled_fraction", number(m.path.crumpledFraction)},
            {"flipped_quads", m.path.flippedQuads},
            {"degenerate_quads", m.path.degenerateQuads},
            {"overlapping_pairs", m.overlaps.overlappingPairs},
            {"safe_radius_m", number(m.overlaps.safeRadius)},
            {"near_overlaps", m.overlaps.nearOverlaps},
            {"middle_walk_length_m", number(m.middleWalk.virtualLength)},
            {"middle_walk_gain_inside", number(m.middleWalk.insideFraction)},
            {"middle_walk_gain_median", number(m.middleWalk.median)},
            {"middle_walk_creases_per_100m", number(m.middleWalk.creasesPer100m)},
            {"cover_walk_gain_inside", number(m.coverWalk.insideFraction)},
            {"cover_walk_gain_median", number(m.coverWalk.median)},
            {"steered_walk_gain_inside", number(m.steeredWalk.insideFraction)},
            {"steered_walk_gain_median", number(m.steeredWalk.gainMedian)},
            {"steered_walk_off_route_p90_m", number(m.steeredWalk.offRouteP90)},
            {"steered_walk_reached_end", m.steeredWalk.reachedEnd}};
}
ordered_json counts(const RunMetrics& m) {
    return {{"spring_pairs", m.path.all.pairs},
            {"high_sensitivity_spring_pairs", m.path.highSensitivity.pairs},
            {"triangles", m.deltaG.all.triangles},
            {"degenerate_triangles", m.deltaG.all.degenerate},
            {"high_detail_triangles", m.deltaG.highDetail.triangles},
            {"navmesh_triangles", m.deltaN.triangles},
            {"delta_v_frames", m.deltaV.frames}};
}

// What the visitor sees (visitor_metrics.h), fractions of the frame; SSIM's p90 and worst are its 10th percentile
// and minimum (the worse tail).
ordered_json visitorJson(const std::optional<VisitorSummary>& v) {
    if (!v) return nullptr;
    const auto stat = [](const VisitorStatistic& s) {
        return ordered_json{{"median", number(s.median)}, {"p90", number(s.p90)}, {"worst", number(s.worst)}};
    };
    return {{"frames", v->frames},
            {"holes", stat(v->holes)},
            {"ghosts", stat(v->ghosts)},
            {"cut_off", stat(v->cutOff)},
            {"faded", stat(v->faded)},
            {"displaced", stat(v->displaced)},
            {"ssim", stat(v->ssim)},
            {"ssim_head_motion_median", number(v->ssimHeadMotionMedian)},
            {"goal_met", visitorGoalMisses(*v).empty()}};
}

// The rigid view's cost on the middle walk (view_motion.h): degrees, and degrees per physical metre.
ordered_json viewMotionJson(const ViewMotionSummary& v) {
    return {{"crab_median_deg", number(v.crabMedian)},
            {"crab_p90_deg", number(v.crabP90)},
            {"crab_worst_deg", number(v.crabWorst)},
            {"view_turn_median_deg_per_m", number(v.turnMedian)},
            {"view_turn_p90_deg_per_m", number(v.turnP90)},
            {"view_turn_undetected_fraction", number(v.turnUndetectedFraction)}};
}

ordered_json runJson(const RunMetrics& m) {
    return {{"table1", table1(m)}, {"table2", table2(m)}, {"table4", table4(m)},
            {"table5", table5(m)}, {"walking", walking(m)}, {"visitor", visitorJson(m.visitor)},
            {"visitor_paper_rendering", visitorJson(m.visitorPaperRendering)},
            {"visitor_mapped_rendering", visitorJson(m.visitorMappedRendering)},
            {"rigid_view_motion", viewMotionJson(m.rigidViewMotion)}, {"counts", counts(m)}};
}

// reductionPercent(without, with) for every number of the tables (walking distortion too).
ordered_json reductions(const ordered_json& with, const ordered_json& without) {
    ordered_json out = ordered_json::object();
    for (const char* table : {"table1", "table2", "table4", "table5"}) {
        ordered_json t = ordered_json::object();
        for (const auto& [key, value] : with[table].items()) {
            const ordered_json& other = without[table][key];
            t[key] = value.is_number() && other.is_number() ? number(reductionPercent(other.get<double>(), value.get<double>()))
                                                             : ordered_json(nullptr);
        }
        out[table] = t;
    }
    return out;
}

// One row of "methods": the numbers a method without M' (S2C) does not have are null. No time: timings.json.
ordered_json methodJson(const MethodRow& row) {
    const RunMetrics* m = row.metrics ? &*row.metrics : nullptr;
    const auto of = [&](auto value) { return m ? number(value(*m)) : ordered_json(nullptr); };
    return {{"key", row.key},
            {"label", row.label},
            {"delta_g_avg", of([](const RunMetrics& x) { return x.deltaG.all.average; })},
            {"delta_g_max", of([](const RunMetrics& x) { return x.deltaG.all.maximum; })},
            {"high_detail_delta_g_avg", of([](const RunMetrics& x) { return x.deltaG.highDetail.average; })},
            {"high_detail_delta_g_max", of([](const RunMetrics& x) { return x.deltaG.highDetail.maximum; })},
            {"delta_n_avg", of([](const RunMetrics& x) { return x.deltaN.average; })},
            {"delta_n_max", of([](const RunMetrics& x) { return x.deltaN.maximum; })},
            {"delta_v_avg", of([](const RunMetrics& x) { return x.deltaV.refinedAverage; })},
            {"angle_change_avg_deg", of([](const RunMetrics& x) { return x.path.all.average; })},
            {"angle_change_max_deg", of([](const RunMetrics& x) { return x.path.all.maximum; })},
            {"translation_gain_mean", number(row.translationGainMean)},
            {"translation_gain_inside_thresholds", number(row.translationGainInside)},
            {"crumpled_pairs", m ? ordered_json(crumpledPairs(*m)) : ordered_json(nullptr)},
            {"flipped_quads", m ? ordered_json(m->path.flippedQuads) : ordered_json(nullptr)},
            {"safe_radius_m", m ? number(m->overlaps.safeRadius) : ordered_json(nullptr)},
            {"middle_walk_gain_inside", m ? number(m->middleWalk.insideFraction) : number(1.0)},
            {"steered_walk_gain_inside", m ? number(m->steeredWalk.insideFraction) : number(1.0)},
            {"resets_per_100m", number(row.resetsPer100m)},
            {"visitor", m ? visitorJson(m->visitor) : ordered_json(nullptr)}};
}

ordered_json metricsDocument(const EvaluationResult& r) {
    const ordered_json with = runJson(r.withGuidance), without = runJson(r.withoutGuidance);
    ordered_json doc = {{"format", "foldvr-metrics"},
            {"version", 1},
            {"project", r.name},
            {"scene", {{"triangles", r.triangles}, {"quads", r.quads}, {"masses", r.masses}, {"spring_pairs", r.springPairs}}},
            {"settings",
             {{"view_frames", r.options.viewFrames},
              {"frame_size", {r.options.view.width, r.options.view.height}},
              {"visibility_resolution", r.options.view.visibilityResolution},
              {"min_projected_area_px2", r.options.view.minProjectedArea}}},
            {"with_feature_guidance", with},
            {"without_feature_guidance", without},
            {"reduction_percent", reductions(with, without)}};
    if (!r.methods.empty()) {
        ordered_json rows = ordered_json::array();
        for (const MethodRow& row : r.methods) rows.push_back(methodJson(row));
        doc["methods"] = rows;
    }
    return doc;
}

std::string fixed(double v, int decimals) {
    if (!std::isfinite(v)) return "-";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

}  // namespace

std::string metricsJson(const EvaluationResult& result) { return metricsDocument(result).dump(2) + "\n"; }

std::string comparisonMarkdown(const std::vector<EvaluationResult>& results) {
    std::string md =
        "| scene | triangles | quads | angle avg FG / no FG (deg) | red. % | high-sens. angle avg FG / no FG | red. % | "
        "delta_g avg FG / no FG | high-detail delta_g avg FG / no FG | red. % | delta_n avg FG / no FG | "
        "delta_v FG / no FG | delta_v no refinement FG / no FG |\n"
        "|---|---:|---:|---|---:|---|---:|---|---|---:|---|---|---|\n";
    for (const EvaluationResult& r : results) {
        const RunMetrics &w = r.withGuidance, &o = r.withoutGuidance;
        auto pair = [](double a, double b, int d) { return fixed(a, d) + " / " + fixed(b, d); };
        md += "| " + r.name + " | " + std::to_string(r.triangles) + " | " + std::to_string(r.quads) + " | " +
              pair(w.path.all.average, o.path.all.average, 2) + " | " +
              fixed(reductionPercent(o.path.all.average, w.path.all.average), 1) + " | " +
              pair(w.path.highSensitivity.average, o.path.highSensitivity.average, 2) + " | " +
              fixed(reductionPercent(o.path.highSensitivity.average, w.path.highSensitivity.average), 1) + " | " +
              pair(w.deltaG.all.average, o.deltaG.all.average, 3) + " | " +
              pair(w.deltaG.highDetail.average, o.deltaG.highDetail.average, 3) + " | " +
              fixed(reductionPercent(o.deltaG.highDetail.average, w.deltaG.highDetail.average), 1) + " | " +
              pair(w.deltaN.average, o.deltaN.average, 3) + " | " + pair(w.deltaV.refinedAverage, o.deltaV.refinedAverage, 3) +
              " | " + pair(w.deltaV.globalAverage, o.deltaV.globalAverage, 3) + " |\n";
    }
    return md;
}

std::string comparisonJson(const std::vector<EvaluationResult>& results) {
    ordered_json rows = ordered_json::array();
    for (const EvaluationResult& r : results) rows.push_back(metricsDocument(r));
    return ordered_json{{"format", "foldvr-comparison"}, {"version", 1}, {"scenes", rows}}.dump(2) + "\n";
}

}  // namespace foldvr
