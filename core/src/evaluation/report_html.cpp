// report.html (evaluation_report.h): plain HTML with a small inline style sheet.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <utility>
#include <vector>
#include <cstdio>
#include <regex>

#include "foldvr/core/evaluation/evaluation_methods.h"
#include "foldvr/core/evaluation/evaluation_report.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

std::string escape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string fixedText(double v, int decimals) {
    if (!std::isfinite(v)) return "-";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

std::string cell(double v, int decimals) { return "<td>" + fixedText(v, decimals) + "</td>"; }

// One row: the metric, with FG, without FG, reduction in percent (left empty where lower is not better: gains).
std::string row(const std::string& name, double with, double without, int decimals, bool lowerIsBetter = true) {
    return "<tr><th>" + escape(name) + "</th>" + cell(with, decimals) + cell(without, decimals) +
           (lowerIsBetter ? cell(reductionPercent(without, with), 1) : std::string("<td></td>")) + "</tr>\n";
}

std::string table(const std::string& title, const std::string& rows) {
    return "<h2>" + escape(title) + "</h2>\n<table>\n<tr><th></th><th>with FG</th><th>without FG</th><th>red. %</th></tr>\n" + rows +
           "</table>\n";
}

// The comparison of methods (docs/evaluation.md "Comparison of methods"): one row per method, "n/a" where a method
// has no M' (S2C).
std::string methodsTable(const std::vector<MethodRow>& rows) {
    if (rows.empty()) return "";
    std::string html =
        "<h2>Comparison of methods on the same scene and walk</h2>\n<p>The isometric mapping and S2C are FoldVR's own "
        "re-implementations of SAM (Dong et al. 2017) and Steer-to-Center (Razzaque; OpenRDW's defaults). S2C has no "
        "folded mesh M', so it has no delta_g, delta_n, delta_v or angle change; it does not scale translation (gain 1) "
        "but resets the walker at the walls. Time: the fold solve (the "
        "sensitivity, shared, not included) or the S2C simulation, measured when it ran (not in metrics.json). Visitor: "
        "on the delta_v frames, the share of pixels where the conventional frame shows a drawn face and the redirected "
        "frame nothing (holes), where the redirected frame shows a face visible nowhere in the conventional one (ghosts), "
        "where both show a drawn face faded all the way by the fog (faded: within the radius, but fog), where the "
        "redirected frame shows a face of the conventional one more than a sixth of the frame's height outside where "
        "that one shows it (displaced: a wall thrown across the view), "
        "and the SSIM against the conventional frame with the same fog, beside that of a 5 cm head motion; red where "
        "the goal (holes median 0, p90 under 1 %, worst under 5 %, ghosts under 1 %) is missed.</p>\n";
    // Figures as rows and methods as columns: a method adds a column of short numbers, where a row per method with a
    // column per figure ran to 19 columns and off the page.
    std::vector<std::pair<std::string, std::vector<std::string>>> figures;
    const auto put = [&](const std::string& figure, size_t method, const std::string& cellHtml) {
        auto at = std::find_if(figures.begin(), figures.end(), [&](const auto& f) { return f.first == figure; });
        if (at == figures.end()) at = figures.insert(figures.end(), {figure, std::vector<std::string>(rows.size(), "<td>n/a</td>")});
        at->second[method] = cellHtml;
    };
    const char* geometric[] = {"delta_g avg", "delta_g max", "high-detail delta_g avg", "high-detail delta_g max", "delta_n avg",
                               "delta_n max", "delta_v avg", "angle change avg (deg)", "angle change max (deg)"};
    for (size_t k = 0; k < rows.size(); ++k) {
        const MethodRow& row = rows[k];
        if (row.metrics) {
            const RunMetrics& m = *row.metrics;
            const double values[] = {m.deltaG.all.average, m.deltaG.all.maximum, m.deltaG.highDetail.average, m.deltaG.highDetail.maximum,
                                     m.deltaN.average,     m.deltaN.maximum,     m.deltaV.refinedAverage,     m.path.all.average,
                                     m.path.all.maximum};
            for (size_t i = 0; i < std::size(values); ++i) put(geometric[i], k, cell(values[i], i < 7 ? 3 : 2));
        } else {
            for (const char* figure : geometric) put(figure, k, "<td>n/a</td>");
        }
        put("translation gain mean", k, cell(row.translationGainMean, 3));
        put("gain in [0.86, 1.26], %", k, cell(100.0 * row.translationGainInside, 1));
        put("steered middle walk: room metres with a gain in [0.86, 1.26], %", k,
            row.metrics ? cell(100.0 * row.metrics->steeredWalk.insideFraction, 1) : cell(100.0, 1));
        put("crumpled pairs", k, row.metrics ? "<td>" + std::to_string(crumpledPairs(*row.metrics)) + "</td>" : "<td>n/a</td>");
        put("flipped quads", k, row.metrics ? "<td>" + std::to_string(row.metrics->path.flippedQuads) + "</td>" : "<td>n/a</td>");
        put("resets per 100 m", k, cell(row.resetsPer100m, 2));
        put("time (s)", k, row.seconds >= 0.0 ? cell(row.seconds, 2) : "<td>n/a</td>");
        if (row.metrics && row.metrics->visitor) {
            const VisitorSummary& v = *row.metrics->visitor;
            const bool met = visitorGoalMisses(v).empty();
            put("visitor holes median / p90 / worst, %", k,
                "<td" + std::string(met ? "" : " style=\"color:#b00\"") + ">" + fixedText(100 * v.holes.median, 1) + " / " +
                    fixedText(100 * v.holes.p90, 1) + " / " + fixedText(100 * v.holes.worst, 1) + "</td>");
            put("ghosts median / worst, %", k, "<td>" + fixedText(100 * v.ghosts.median, 1) + " / " + fixedText(100 * v.ghosts.worst, 1) + "</td>");
            put("faded median / p90, %", k, "<td>" + fixedText(100 * v.faded.median, 1) + " / " + fixedText(100 * v.faded.p90, 1) + "</td>");
            put("displaced median / p90, %", k,
                "<td>" + fixedText(100 * v.displaced.median, 1) + " / " + fixedText(100 * v.displaced.p90, 1) + "</td>");
            put("SSIM median (head motion)", k, "<td>" + fixedText(v.ssim.median, 3) + " (" + fixedText(v.ssimHeadMotionMedian, 3) + ")</td>");
        } else {
            for (const char* figure : {"visitor holes median / p90 / worst, %", "ghosts median / worst, %", "faded median / p90, %",
                                       "displaced median / p90, %", "SSIM median (head motion)"})
                put(figure, k, "<td>n/a</td>");
        }
        // The rigid view's cost and the mapped rendering beside it (docs/method.md "The rigid view").
        const std::optional<VisitorSummary> mapped = row.metrics ? row.metrics->visitorMappedRendering : std::nullopt;
        put("mapped into P: holes median / p90, %", k,
            mapped ? "<td>" + fixedText(100 * mapped->holes.median, 1) + " / " + fixedText(100 * mapped->holes.p90, 1) + "</td>" : "<td>n/a</td>");
        put("rigid view: crab median, deg / view turn median, deg/m", k,
            row.metrics ? "<td>" + fixedText(row.metrics->rigidViewMotion.crabMedian, 1) + " / " +
                              fixedText(row.metrics->rigidViewMotion.turnMedian, 1) + "</td>"
                        : "<td>n/a</td>");
    }
    html += "<table>\n<tr><th>figure</th>";
    for (const MethodRow& row : rows) html += "<th>" + escape(row.label) + "</th>";
    html += "</tr>\n";
    for (const auto& [figure, cells] : figures) {
        html += "<tr><th>" + escape(figure) + "</th>";
        for (const std::string& c : cells) html += c;
        html += "</tr>\n";
    }
    return html + "</table>\n";
}

}  // namespace

std::string evaluationReportHtml(const EvaluationResult& r, const std::vector<ReportFigure>& figures) {
    const RunMetrics &w = r.withGuidance, &o = r.withoutGuidance;
    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>FoldVR evaluation: " + escape(r.name) +
        "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1400px}table{border-collapse:collapse;margin-bottom:1em}"
        "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th:first-child{text-align:left}"
        "figure{display:inline-block;margin:0 1em 1em 0;vertical-align:top}img{max-width:100%}"
        "figcaption{font-size:90%;max-width:900px}</style>\n</head>\n<body>\n<h1>FoldVR evaluation: " + escape(r.name) + "</h1>\n";
    char summary[512];
    std::snprintf(summary, sizeof summary,
                  "<p>%zu scene triangles, %zu quads of M, %zu masses, %zu spring pairs; delta_v over %zu walkthrough frames "
                  "measured at %dx%d px. Reduction = (without - with) / without.</p>\n",
                  r.triangles, r.quads, r.masses, r.springPairs, r.options.viewFrames, r.options.view.width, r.options.view.height);
    html += summary;
    html += table("Table 1: path distortion (angle change of spring pairs, degrees)",
                  row("whole path, average", w.path.all.average, o.path.all.average, 2) +
                      row("whole path, maximum", w.path.all.maximum, o.path.all.maximum, 2) +
                      row("top-50 % sensitivity, average", w.path.highSensitivity.average, o.path.highSensitivity.average, 2) +
                      row("top-50 % sensitivity, maximum", w.path.highSensitivity.maximum, o.path.highSensitivity.maximum, 2));
    html += table("Table 2: view-independent distortion delta_g of scene triangles",
                  row("all triangles, average", w.deltaG.all.average, o.deltaG.all.average, 3) +
                      row("all triangles, maximum", w.deltaG.all.maximum, o.deltaG.all.maximum, 3) +
                      row("top-50 % feature density, average", w.deltaG.highDetail.average, o.deltaG.highDetail.average, 3) +
                      row("top-50 % feature density, maximum", w.deltaG.highDetail.maximum, o.deltaG.highDetail.maximum, 3));
    html += table("Table 4: navigation-mesh distortion delta_n",
                  row("average", w.deltaN.average, o.deltaN.average, 3) + row("maximum", w.deltaN.maximum, o.deltaN.maximum, 3));
    html += table("Table 5: view-dependent distortion delta_v (mean over frames)",
                  row("with refinement, average", w.deltaV.refinedAverage, o.deltaV.refinedAverage, 3) +
                      row("with refinement, worst frame", w.deltaV.refinedMaximum, o.deltaV.refinedMaximum, 3) +
                      row("with refinement, median (mean over frames)", w.deltaV.refinedMedian, o.deltaV.refinedMedian, 3) +
                      row("global map only, average", w.deltaV.globalAverage, o.deltaV.globalAverage, 3) +
                      row("global map only, median (mean over frames)", w.deltaV.globalMedian, o.deltaV.globalMedian, 3) +
                      row("global map only, worst frame", w.deltaV.globalMaximum, o.deltaV.globalMaximum, 3) +
                      row("stretch sigma_max / sigma_min with refinement, median", w.deltaV.refinedStretchMedian,
                          o.deltaV.refinedStretchMedian, 3) +
                      row("stretch sigma_max / sigma_min, global map only, median", w.deltaV.globalStretchMedian,
                          o.deltaV.globalStretchMedian, 3) +
                      row("stretch inside one refinement region, with refinement, median", w.deltaV.refinedStretchMedianOneRegion,
                          o.deltaV.refinedStretchMedianOneRegion, 3) +
                      row("stretch inside one refinement region, global map only, median", w.deltaV.globalStretchMedianOneRegion,
                          o.deltaV.globalStretchMedianOneRegion, 3) +
                      row("triangles inside one refinement region, %", 100.0 * w.deltaV.oneRegionFraction,
                          100.0 * o.deltaV.oneRegionFraction, 1, false));
    html += table("Walking distortion",
                  row("translation gain, mean", w.path.gainMean, o.path.gainMean, 3, false) +
                      row("translation gain, minimum", w.path.gainMin, o.path.gainMin, 3, false) +
                      row("translation gain, maximum", w.path.gainMax, o.path.gainMax, 3, false) +
                      row("springs with gain in [0.86, 1.26], %", 100.0 * w.path.gainInsideThresholds, 100.0 * o.path.gainInsideThresholds, 1, false) +
                      row("crumpled spring pairs, %", 100.0 * w.path.crumpledFraction, 100.0 * o.path.crumpledFraction, 1) +
                      row("flipped quads of M'", double(w.path.flippedQuads), double(o.path.flippedQuads), 0) +
                      row("a visitor steering along the middle walk: room metres with a gain in [0.86, 1.26], %",
                          100.0 * w.steeredWalk.insideFraction, 100.0 * o.steeredWalk.insideFraction, 1, false) +
                      row("the steering visitor's distance off the route, 90th percentile, m", w.steeredWalk.offRouteP90,
                          o.steeredWalk.offRouteP90, 2));
    html += methodsTable(r.methods);
    if (!figures.empty()) html += "<h2>Figures</h2>\n";
    for (const ReportFigure& f : figures) {
        FOLDVR_CHECK(!f.file.empty() && f.file[0] != '/' && f.file.find("..") == std::string::npos, "figure files lie beside the report");
        html += "<figure><h3>" + escape(f.title) + "</h3><img src=\"" + escape(f.file) + "\" alt=\"" + escape(f.title) +
                "\"><figcaption>" + escape(f.caption) + "</figcaption></figure>\n";
    }
    html += "</body>\n</html>\n";
    return html;
}

std::vector<std::string> reportImageSources(const std::string& html) {
    std::vector<std::string> out;
    const std::regex img("<img\\s[^>]*src=\"([^\"]*)\"", std::regex::icase);
    for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it) out.push_back((*it)[1]);
    return out;
}

}  // namespace foldvr
