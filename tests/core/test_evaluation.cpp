// The evaluate stage (evaluation.h): the identity folding scores no distortion anywhere, metrics.json is
// deterministic and carries every documented key, and the stored foldings read back as written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include <nlohmann/json.hpp>

#include "foldvr/core/evaluation/evaluation.h"
#include "foldvr/core/evaluation/evaluation_methods.h"
#include "foldvr/core/evaluation/evaluation_report.h"
#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"
#include "mesh_builders.h"
#include "test_support.h"

namespace foldvr {
namespace {

void quad(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    for (const glm::vec3& p : {a, b, c, a, c, d}) {
        s.indices.push_back(std::uint32_t(s.vertices.size()));
        s.vertices.push_back({p, glm::vec3(0, 1, 0), glm::vec2(p.x, p.z)});
    }
}

// A 4 x 3 m room: floor cells of 0.5 m and four 2 m walls.
Scene roomScene() {
    Scene s;
    for (float x = 0; x < 4.0f - 1e-4f; x += 0.5f)
        for (float z = 0; z < 3.0f - 1e-4f; z += 0.5f) quad(s, {x, 0, z}, {x, 0, z + 0.5f}, {x + 0.5f, 0, z + 0.5f}, {x + 0.5f, 0, z});
    quad(s, {0, 0, 0}, {0, 2, 0}, {4, 2, 0}, {4, 0, 0});
    quad(s, {0, 0, 3}, {4, 0, 3}, {4, 2, 3}, {0, 2, 3});
    quad(s, {0, 0, 0}, {0, 0, 3}, {0, 2, 3}, {0, 2, 0});
    quad(s, {4, 0, 0}, {4, 2, 0}, {4, 2, 3}, {4, 0, 3});
    s.ranges = {{0, std::uint32_t(s.indices.size()), -1, true}};
    return s;
}

Folding identityRun(const NavMesh& m, const MassSpringSystem& system) {
    Folding d;
    d.fitted = true;
    for (size_t v = 0; v < m.vertexCount(); ++v) d.vertices.push_back(m.vertex(int(v)));
    d.masses = system.rest;
    d.pairAngleChange.assign(system.pairs.size(), 0.0);
    d.springLengthRatio.assign(system.springs.size(), 1.0);
    return d;
}

struct Fixture {
    Scene scene = roomScene();
    NavMesh navmesh = test::grid(4, 3);
    MassSpringSystem system = buildMassSpringSystem(navmesh);
    RecordingContext context;
    Atlas atlas = buildAtlas(scene, AtlasOptions{}, context);
    FeatureMap features;
    Project project;
    EvaluationFoldings foldings;
    EvaluationOptions options;
    Fixture() {
        features.f.assign(atlas.texelTriangle.size(), 0.0f);
        features.g = features.f;
        for (size_t t = 0; t < features.f.size(); ++t)
            if (atlas.texelTriangle[t] >= 0) features.f[t] = 0.3f + 0.3f * std::sin(3.0f * atlas.texelPosition(scene, t).x);
        project.file = "/nowhere/room.foldvr";
        foldings.foldFingerprint = "0123456789abcdef";
        foldings.sensitivity.resize(system.massCount());
        for (size_t i = 0; i < system.massCount(); ++i) foldings.sensitivity[i] = double(i % 7);
        foldings.withGuidance = foldings.withoutGuidance = identityRun(navmesh, system);
        // The unguided run: everything halved about the origin (delta_n and delta_g 2, gain 2).
        for (glm::dvec2& v : foldings.withoutGuidance.vertices) v *= 0.5;
        for (glm::dvec2& v : foldings.withoutGuidance.masses) v *= 0.5;
        foldings.withoutGuidance.springLengthRatio.assign(system.springs.size(), 0.5);
        options.viewFrames = 4;
    }
};

TEST(Evaluation, IdentityFoldingHasNoDistortionAndHalvingScoresTwo) {
    Fixture fx;
    const EvaluationResult r = evaluateFoldings(fx.project, fx.scene, fx.navmesh, fx.atlas, fx.features, fx.foldings, fx.options, fx.context);
    EXPECT_EQ(r.name, "room");
    const RunMetrics& w = r.withGuidance;
    EXPECT_NEAR(w.path.all.average, 0.0, 1e-12);
    EXPECT_NEAR(w.deltaN.average, 1.0, 1e-9);
    EXPECT_NEAR(w.deltaG.all.average, 1.0, 1e-6);
    EXPECT_NEAR(w.deltaG.highDetail.maximum, 1.0, 1e-6);
    EXPECT_GT(w.deltaG.highDetail.triangles, 0u);
    EXPECT_LT(w.deltaG.highDetail.triangles, w.deltaG.all.triangles);
    EXPECT_EQ(w.deltaV.frames, 4u);
    EXPECT_NEAR(w.deltaV.refinedAverage, 1.0, 1e-4);
    EXPECT_NEAR(w.deltaV.globalAverage, 1.0, 1e-4);
    const RunMetrics& o = r.withoutGuidance;
    EXPECT_NEAR(o.deltaN.average, 2.0, 1e-9);
    EXPECT_NEAR(o.deltaG.all.average, 2.0, 1e-5);  // floor and walls alike: the top view halved, heights kept
    EXPECT_NEAR(o.path.gainMean, 2.0, 1e-12);
    EXPECT_EQ(o.path.gainInsideThresholds, 0.0);
}

TEST(Evaluation, MetricsJsonHasEveryDocumentedKeyAndIsDeterministic) {
    Fixture fx;
    const EvaluationResult a = evaluateFoldings(fx.project, fx.scene, fx.navmesh, fx.atlas, fx.features, fx.foldings, fx.options, fx.context);
    const EvaluationResult b = evaluateFoldings(fx.project, fx.scene, fx.navmesh, fx.atlas, fx.features, fx.foldings, fx.options, fx.context);
    const std::string text = metricsJson(a);
    EXPECT_EQ(text, metricsJson(b));
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_EQ(j["format"], "foldvr-metrics");
    for (const char* run : {"with_feature_guidance", "without_feature_guidance"}) {
        for (const char* key : {"angle_change_avg_deg", "angle_change_max_deg", "high_sensitivity_angle_change_avg_deg",
                                "high_sensitivity_angle_change_max_deg"})
            EXPECT_TRUE(j[run]["table1"][key].is_number()) << run << " " << key;
        for (const char* key : {"delta_g_avg", "delta_g_max", "high_detail_delta_g_avg", "high_detail_delta_g_max"})
            EXPECT_TRUE(j[run]["table2"][key].is_number()) << run << " " << key;
        for (const char* key : {"delta_n_avg", "delta_n_max"}) EXPECT_TRUE(j[run]["table4"][key].is_number()) << key;
        for (const char* key : {"delta_v_avg", "delta_v_max", "delta_v_no_refinement_avg", "delta_v_no_refinement_max", "delta_v_median",
                                "delta_v_no_refinement_median", "stretch_v_median", "stretch_v_no_refinement_median",
                                "stretch_v_one_region_median", "stretch_v_one_region_no_refinement_median", "one_region_fraction"})
            EXPECT_TRUE(j[run]["table5"][key].is_number()) << key;
        for (const char* key : {"translation_gain_mean", "translation_gain_min", "translation_gain_max",
                                "translation_gain_inside_thresholds", "crumpled_fraction", "flipped_quads", "degenerate_quads"})
            EXPECT_TRUE(j[run]["walking"][key].is_number()) << key;
    }
    // (without - with) / without: delta_g 2 -> 1 is a 50 % reduction.
    EXPECT_NEAR(j["reduction_percent"]["table2"]["delta_g_avg"].get<double>(), 50.0, 1e-3);
    EXPECT_NEAR(j["reduction_percent"]["table4"]["delta_n_avg"].get<double>(), 50.0, 1e-6);
    const nlohmann::json rows = nlohmann::json::parse(comparisonJson({a, b}));
    EXPECT_EQ(rows["scenes"].size(), 2u);
    const std::string md = comparisonMarkdown({a, b});
    EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 4);  // header, rule, two rows
}

TEST(Evaluation, RunsPipelinedScoreEachRunInOrderOnTheCallersThreadAsEvaluateRunDoes) {
    Fixture fx;
    // The visitor's scores stand in for the GL renders: they record which run they were called for and on which
    // thread.
    std::vector<std::pair<size_t, std::thread::id>> calls;
    EvaluationOptions options = fx.options;
    options.scoreVisitor = [&](const Folding& run, RedirectedScene&&, const std::vector<WalkFrame>& frames) {
        calls.push_back({run.vertices.size() == fx.foldings.withGuidance.vertices.size() && run.vertices == fx.foldings.withGuidance.vertices ? 0u : 1u,
                         std::this_thread::get_id()});
        VisitorScores scores;
        scores.rendering.frames = frames.size();
        return scores;
    };
    const std::vector<RunRequest> requests = {{&fx.foldings.withoutGuidance, &fx.foldings.sensitivity, &options},
                                              {&fx.foldings.withGuidance, &fx.foldings.sensitivity, &options},
                                              {&fx.foldings.withoutGuidance, &fx.foldings.sensitivity, &options}};
    const std::vector<RunMetrics> runs = evaluateRuns(fx.project, fx.scene, fx.navmesh, fx.atlas, fx.features, fx.system, requests, fx.context);
    ASSERT_EQ(runs.size(), 3u);
    ASSERT_EQ(calls.size(), 3u);
    EXPECT_EQ(calls[0].first, 1u);
    EXPECT_EQ(calls[1].first, 0u);
    EXPECT_EQ(calls[2].first, 1u);
    for (const auto& call : calls) EXPECT_EQ(call.second, std::this_thread::get_id());
    for (size_t i = 0; i < requests.size(); ++i) {
        const RunMetrics alone = evaluateRun(fx.project, fx.scene, fx.navmesh, fx.atlas, fx.features, fx.system, fx.foldings.sensitivity,
                                             *requests[i].run, fx.options, fx.context);
        EXPECT_EQ(runs[i].deltaG.all.average, alone.deltaG.all.average) << i;
        EXPECT_EQ(runs[i].deltaN.average, alone.deltaN.average) << i;
        EXPECT_EQ(runs[i].deltaV.refinedAverage, alone.deltaV.refinedAverage) << i;
        EXPECT_EQ(runs[i].path.gainMean, alone.path.gainMean) << i;
        EXPECT_EQ(runs[i].frames.size(), alone.frames.size()) << i;
        ASSERT_TRUE(runs[i].visitor.has_value()) << i;
        EXPECT_EQ(runs[i].visitor->frames, runs[i].frames.size());
    }
}

TEST(Evaluation, AFailedScoreEndsThePipelineWithItsError) {
    Fixture fx;
    EvaluationOptions options = fx.options;
    size_t scored = 0;
    options.scoreVisitor = [&](const Folding&, RedirectedScene&&, const std::vector<WalkFrame>&) -> VisitorScores {
        if (++scored == 2) throw InputError("scores", "the second run's frames failed");
        return {};
    };
    const std::vector<RunRequest> requests(3, RunRequest{&fx.foldings.withGuidance, &fx.foldings.sensitivity, &options});
    EXPECT_THROW(evaluateRuns(fx.project, fx.scene, fx.navmesh, fx.atlas, fx.features, fx.system, requests, fx.context), InputError);
    EXPECT_EQ(scored, 2u);
}

TEST(Evaluation, StoredFoldingsReadBackAndMismatchesAreRejected) {
    Fixture fx;
    const std::string path = (test::scratchDir() / "evaluation_foldings.json").string();
    EXPECT_FALSE(loadEvaluationFoldings(path, fx.navmesh, fx.system).has_value());
    saveEvaluationFoldings(path, fx.foldings);
    const auto back = loadEvaluationFoldings(path, fx.navmesh, fx.system);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->foldFingerprint, fx.foldings.foldFingerprint);
    EXPECT_EQ(back->sensitivity, fx.foldings.sensitivity);
    EXPECT_EQ(back->withoutGuidance.vertices, fx.foldings.withoutGuidance.vertices);
    EXPECT_EQ(back->withoutGuidance.springLengthRatio, fx.foldings.withoutGuidance.springLengthRatio);
    const NavMesh other = test::grid(3, 3);
    EXPECT_THROW(loadEvaluationFoldings(path, other, buildMassSpringSystem(other)), InputError);
    test::writeFile(path, "{\"format\": \"something else\"}");
    EXPECT_THROW(loadEvaluationFoldings(path, fx.navmesh, fx.system), InputError);
}

}  // namespace
}  // namespace foldvr

namespace foldvr {
namespace {

TEST(EvaluationReport, ListsTheTablesAndEveryFigureAsARelativeImage) {
    EvaluationResult r;
    r.name = "a <scene> & more";
    r.withGuidance.path.all.average = 1.0;
    r.withoutGuidance.path.all.average = 4.0;
    const std::string html = evaluationReportHtml(r, {{"one.png", "Fig. 1", "first"}, {"two.png", "Fig. 2", "second"}});
    EXPECT_EQ(reportImageSources(html), (std::vector<std::string>{"one.png", "two.png"}));
    EXPECT_NE(html.find("a &lt;scene&gt; &amp; more"), std::string::npos);  // escaped
    EXPECT_NE(html.find("<td>75.0</td>"), std::string::npos);              // (4 - 1) / 4
    for (const char* table : {"Table 1", "Table 2", "Table 4", "Table 5", "Walking distortion"})
        EXPECT_NE(html.find(table), std::string::npos) << table;
}

// The method comparison rows: a folding's numbers, S2C's nulls, times only in timings.json and the report.
TEST(EvaluationMethods, RowsGoToMetricsJsonWithoutTimesAndS2CHasNoMPrime) {
    EvaluationResult r;
    r.name = "rows";
    RunMetrics m;
    m.deltaG.all.average = 1.5;
    m.deltaN.maximum = 2.25;
    m.path.all.pairs = 40;
    m.path.crumpledFraction = 0.1;  // 4 of 40 pairs
    m.path.flippedQuads = 3;
    m.path.gainMean = 0.9;
    m.path.gainInsideThresholds = 0.75;
    const std::string without = metricsJson(r);
    EXPECT_FALSE(nlohmann::json::parse(without).contains("methods"));  // unchanged when the comparison did not run
    SteerToCenterResult walk;
    walk.resetsPer100m = 12.5;
    for (size_t i = 0; i < 4; ++i) r.methods.push_back(foldingRow(i, m, 1.25 + double(i)));
    r.methods.push_back(steerToCenterRow(walk, -1.0));
    const std::string text = metricsJson(r);
    EXPECT_EQ(text.find("1.25"), std::string::npos);  // no time in metrics.json
    const nlohmann::json rows = nlohmann::json::parse(text)["methods"];
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_EQ(rows[0]["key"], "mass_spring_fg");
    EXPECT_EQ(rows[2]["label"], "isometric (SAM-style)");
    EXPECT_EQ(rows[1]["delta_g_avg"], 1.5);
    EXPECT_EQ(rows[1]["delta_n_max"], 2.25);
    EXPECT_EQ(rows[1]["crumpled_pairs"], 4);
    EXPECT_EQ(rows[1]["flipped_quads"], 3);
    EXPECT_EQ(rows[1]["translation_gain_mean"], 0.9);
    EXPECT_EQ(rows[1]["translation_gain_inside_thresholds"], 0.75);
    EXPECT_EQ(rows[1]["resets_per_100m"], 0.0);
    EXPECT_EQ(rows[4]["key"], "s2c");
    EXPECT_TRUE(rows[4]["delta_g_avg"].is_null());
    EXPECT_TRUE(rows[4]["flipped_quads"].is_null());
    EXPECT_EQ(rows[4]["translation_gain_mean"], 1.0);
    EXPECT_EQ(rows[4]["resets_per_100m"], 12.5);
    const nlohmann::json timings = nlohmann::json::parse(methodTimingsJson(r));
    EXPECT_EQ(timings["methods"][3]["seconds"], 4.25);
    EXPECT_TRUE(timings["methods"][4]["seconds"].is_null());  // unknown
    const std::string html = evaluationReportHtml(r, {});
    // Methods as columns (S2C the last), figures as rows: S2C has no delta_g.
    EXPECT_NE(html.find("<th>S2C</th></tr>"), std::string::npos);
    const size_t deltaG = html.find("<tr><th>delta_g avg</th>");
    ASSERT_NE(deltaG, std::string::npos);
    const std::string deltaGRow = html.substr(deltaG, html.find("</tr>", deltaG) - deltaG);
    EXPECT_EQ(deltaGRow.substr(deltaGRow.rfind("<td>")), "<td>n/a</td>") << deltaGRow;
    EXPECT_NE(html.find("<td>4.25</td>"), std::string::npos);
    EXPECT_NE(html.find("<td>12.50</td>"), std::string::npos);
}

}  // namespace
}  // namespace foldvr
