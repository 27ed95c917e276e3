// foldvr evaluate end to end on a small corridor navigation mesh inside the sample scene (baked coarsely, so the
// test takes seconds; the sample project itself needs minutes to fold both runs): runs the stale stages, writes
// metrics.json with every documented key (the same bytes on a second run), a report whose every <img> is a
// readable PNG (and that headless Chromium opens with no missing image: required by .ci/test, skipped elsewhere
// when it is not installed), and the batch comparison;
// with the baselines, the method comparison rows (mass-spring, isometric, S2C) in metrics.json "methods",
// report.html and timings.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/cli_support.h"
#include "cli/corridor_project.h"
#include "foldvr/core/evaluation/evaluation_report.h"
#include "foldvr/core/scene/image.h"

namespace fs = std::filesystem;
using foldvr::test::corridorProject;
using foldvr::test::runFoldvr;
using foldvr::test::sample;

namespace {

// The keys docs/formats.md "metrics.json" documents for each run.
const std::map<std::string, std::vector<std::string>> kRunKeys = {
    {"table1", {"angle_change_avg_deg", "angle_change_max_deg", "high_sensitivity_angle_change_avg_deg", "high_sensitivity_angle_change_max_deg"}},
    {"table2", {"delta_g_avg", "delta_g_max", "high_detail_delta_g_avg", "high_detail_delta_g_max"}},
    {"table4", {"delta_n_avg", "delta_n_max"}},
    {"table5", {"delta_v_avg", "delta_v_max", "delta_v_no_refinement_avg", "delta_v_no_refinement_max", "delta_v_median",
                "delta_v_no_refinement_median", "stretch_v_median", "stretch_v_no_refinement_median",
                "stretch_v_one_region_median", "stretch_v_one_region_no_refinement_median", "one_region_fraction"}},
    {"walking", {"translation_gain_mean", "translation_gain_min", "translation_gain_max", "translation_gain_inside_thresholds",
                 "crumpled_fraction", "flipped_quads", "degenerate_quads", "overlapping_pairs", "safe_radius_m", "near_overlaps", "middle_walk_length_m", "middle_walk_gain_inside",
                 "middle_walk_gain_median", "middle_walk_creases_per_100m", "cover_walk_gain_inside", "cover_walk_gain_median", "steered_walk_gain_inside",
                 "steered_walk_gain_median", "steered_walk_off_route_p90_m"}},
    {"counts", {"spring_pairs", "high_sensitivity_spring_pairs", "triangles", "degenerate_triangles", "high_detail_triangles",
                "navmesh_triangles", "delta_v_frames"}},
};

// The keys of every row of metrics.json "methods" (docs/formats.md), and the rows in order.
const std::vector<std::string> kMethodRowKeys = {
    "key", "label", "delta_g_avg", "delta_g_max", "high_detail_delta_g_avg", "high_detail_delta_g_max", "delta_n_avg",
    "delta_n_max", "delta_v_avg", "angle_change_avg_deg", "angle_change_max_deg", "translation_gain_mean",
    "translation_gain_inside_thresholds", "crumpled_pairs", "flipped_quads", "safe_radius_m", "middle_walk_gain_inside", "steered_walk_gain_inside", "resets_per_100m", "visitor"};
const std::vector<std::string> kMethodLabels = {"mass-spring with FG", "mass-spring without FG", "isometric (SAM-style)",
                                                "isometric with FG", "S2C"};

// Counts the images a browser could not load once the page has loaded, into an attribute of <body>.
const char* kBrokenImageProbe =
    "<script>window.addEventListener('load', () => { const broken = [...document.images].filter("
    "i => !i.complete || i.naturalWidth === 0); document.body.setAttribute('data-broken-images', String(broken.length));"
    // Whether every table fits the window's width (the page must not scroll sideways at 1300 px).
    " const wide = [...document.querySelectorAll('table')].filter(t => t.getBoundingClientRect().right > window.innerWidth);"
    " document.body.setAttribute('data-tables-too-wide', String(wide.length)); });"
    "</script>";

}  // namespace

TEST(CliEvaluate, RunsTheStaleStagesAndWritesEveryDocumentedKeyAndAReport) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = corridorProject(dir / "p");
    auto r = runFoldvr("evaluate " + project + " --out " + (dir / "out").string() + " --frames 4");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("baking"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("folding with and without"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir / "p" / "corridor.foldvr.d" / "fold.json"));  // the fold stage's own results too
    EXPECT_EQ(runFoldvr("info " + project).exitCode, 0);

    const std::string text = foldvr::test::readFile(dir / "out" / "metrics.json");
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_EQ(j["format"], "foldvr-metrics");
    EXPECT_EQ(j["project"], "corridor");
    for (const char* key : {"triangles", "quads", "masses", "spring_pairs"}) EXPECT_TRUE(j["scene"][key].is_number()) << key;
    for (const char* run : {"with_feature_guidance", "without_feature_guidance"})
        for (const auto& [table, keys] : kRunKeys)
            for (const std::string& key : keys)  // R* is null where nothing overlaps
                EXPECT_TRUE(j[run][table][key].is_number() || (key == "safe_radius_m" && j[run][table][key].is_null()))
                    << run << "." << table << "." << key;
    for (const auto& [table, keys] : kRunKeys) {
        if (table.rfind("table", 0) != 0) continue;  // reductions are of the paper's tables
        for (const std::string& key : keys) EXPECT_TRUE(j["reduction_percent"][table].contains(key)) << table << "." << key;
    }
    EXPECT_EQ(j["with_feature_guidance"]["counts"]["delta_v_frames"].get<int>() > 0, true);
    // The default rendering is the rigid view: the mapped renderings, FoldVR's and the paper's, are scored beside
    // it on the same frames, and the rigid view's cost on the middle walk.
    for (const char* run : {"with_feature_guidance", "without_feature_guidance"}) {
        for (const char* row : {"visitor_paper_rendering", "visitor_mapped_rendering"}) {
            ASSERT_TRUE(j[run][row].is_object()) << run << "." << row;
            EXPECT_EQ(j[run][row]["frames"], j[run]["visitor"]["frames"]);
        }
        EXPECT_LT(j[run]["visitor_mapped_rendering"]["ghosts"]["worst"].get<double>(), 0.005)
            << "shown faces only draws no face the conventional frame hides";
        // Nothing is cut or faded in the rigid view: the whole scene is drawn unmapped.
        EXPECT_EQ(j[run]["visitor"]["cut_off"]["worst"].get<double>(), 0.0);
        EXPECT_EQ(j[run]["visitor"]["faded"]["worst"].get<double>(), 0.0);
        for (const char* key : {"crab_median_deg", "crab_p90_deg", "crab_worst_deg", "view_turn_median_deg_per_m", "view_turn_p90_deg_per_m",
                                "view_turn_undetected_fraction"})
            EXPECT_TRUE(j[run]["rigid_view_motion"][key].is_number()) << run << "." << key;
        // A visitor steering along the corridor's middle reaches its end, near the route.
        EXPECT_EQ(j[run]["walking"]["steered_walk_reached_end"], true) << run;
        // Walking near the route, they feel about the gain the route has (the corridor is shrunk into P: gain ~2).
        const double routeGain = j[run]["walking"]["middle_walk_gain_median"].get<double>();
        EXPECT_NEAR(j[run]["walking"]["steered_walk_gain_median"].get<double>(), routeGain, 0.2 * routeGain) << run;
        EXPECT_LT(j[run]["walking"]["steered_walk_off_route_p90_m"].get<double>(), 0.5) << run;
    }

    // The method comparison: five rows on the same walk; the mass-spring rows repeat the tables above; S2C has no M'.
    const nlohmann::json& methods = j["methods"];
    ASSERT_EQ(methods.size(), kMethodLabels.size()) << methods.dump(1);
    for (size_t i = 0; i < methods.size(); ++i) {
        EXPECT_EQ(methods[i]["label"], kMethodLabels[i]);
        EXPECT_EQ(methods[i].size(), kMethodRowKeys.size()) << methods[i].dump();
        for (const std::string& key : kMethodRowKeys) EXPECT_TRUE(methods[i].contains(key)) << i << "." << key;
        EXPECT_FALSE(methods[i].contains("seconds"));  // times stay out of metrics.json
    }
    EXPECT_EQ(methods[0]["delta_g_avg"], j["with_feature_guidance"]["table2"]["delta_g_avg"]);
    // What the visitor sees, per folding: fractions in [0, 1], SSIM in [-1, 1]; S2C has none.
    for (size_t i = 0; i < 4; ++i) {
        const nlohmann::json& v = methods[i]["visitor"];
        ASSERT_TRUE(v.is_object()) << i << ": " << methods[i].dump();
        EXPECT_EQ(v["frames"], j["settings"]["view_frames"]);
        for (const char* key : {"holes", "ghosts", "cut_off", "faded"})
            for (const char* at : {"median", "p90", "worst"}) {
                const double x = v[key][at].get<double>();
                EXPECT_TRUE(x >= 0.0 && x <= 1.0) << i << "." << key << "." << at << " = " << x;
            }
        EXPECT_LE(v["holes"]["median"].get<double>(), v["holes"]["worst"].get<double>());
        EXPECT_GE(v["ssim"]["median"].get<double>(), v["ssim"]["worst"].get<double>());  // SSIM's worst is its minimum
        EXPECT_TRUE(v["goal_met"].is_boolean());
    }
    EXPECT_TRUE(methods[4]["visitor"].is_null());
    EXPECT_EQ(methods[0]["visitor"], j["with_feature_guidance"]["visitor"]);
    EXPECT_EQ(methods[1]["delta_n_max"], j["without_feature_guidance"]["table4"]["delta_n_max"]);
    EXPECT_EQ(methods[1]["translation_gain_mean"], j["without_feature_guidance"]["walking"]["translation_gain_mean"]);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(methods[i]["resets_per_100m"], 0.0) << i;  // a folding needs no reset
        EXPECT_TRUE(methods[i]["delta_v_avg"].is_number()) << i;
        EXPECT_GE(methods[i]["delta_g_avg"].get<double>(), 1.0) << i;  // delta_g is at least 1 (1: undistorted)
    }
    // The corridor (16 m of quads) folds into 4 x 4 m without a flipped triangle (the isometric barrier prevents them).
    EXPECT_EQ(methods[2]["flipped_quads"], 0);
    EXPECT_EQ(methods[3]["flipped_quads"], 0);
    for (const char* key : {"delta_g_avg", "delta_n_avg", "delta_v_avg", "angle_change_avg_deg", "crumpled_pairs", "flipped_quads"})
        EXPECT_TRUE(methods[4][key].is_null()) << key;
    EXPECT_EQ(methods[4]["translation_gain_mean"], 1.0);
    EXPECT_EQ(methods[4]["translation_gain_inside_thresholds"], 1.0);
    EXPECT_GT(methods[4]["resets_per_100m"].get<double>(), 0.0);  // a 10 m leg cannot be walked straight in 4 x 4 m
    const nlohmann::json timings = nlohmann::json::parse(foldvr::test::readFile(dir / "out" / "timings.json"));
    ASSERT_EQ(timings["methods"].size(), kMethodLabels.size());
    for (const nlohmann::json& t : timings["methods"]) EXPECT_GE(t["seconds"].get<double>(), 0.0) << t.dump();
    EXPECT_TRUE(fs::exists(dir / "p" / "corridor.foldvr.d" / "evaluation_foldings_isometric.json"));

    // Every image of the report is a PNG beside it.
    const std::string html = foldvr::test::readFile(dir / "out" / "report.html");
    const std::vector<std::string> images = foldvr::reportImageSources(html);
    EXPECT_GE(images.size(), 7u);
    for (const char* figure : {"methods_frames.png", "s2c_trajectory.png"})
        EXPECT_NE(std::find(images.begin(), images.end(), figure), images.end()) << figure;
    for (const std::string& label : kMethodLabels) EXPECT_NE(html.find("<th>" + label + "</th>"), std::string::npos) << label;  // a column each
    EXPECT_NE(html.find("<td>n/a</td>"), std::string::npos);  // S2C's missing M' figures
    for (const std::string& src : images) {
        const foldvr::ImageRGBA8 png = foldvr::readPng((dir / "out" / src).string());
        EXPECT_GT(png.width, 16) << src;
        EXPECT_EQ(foldvr::test::readFile(dir / "out" / src).substr(1, 3), "PNG") << src;
    }

    // And it opens in a browser with no missing image: headless Chromium (Debian's package) when installed.
    if (std::system("command -v chromium > /dev/null 2>&1") == 0) {
        std::string page = html;
        page.insert(page.rfind("</body>"), kBrokenImageProbe);
        foldvr::test::writeFile(dir / "out" / "report_check.html", page);
        const std::string command = "timeout 120 chromium --headless=new --no-sandbox --disable-gpu --virtual-time-budget=10000 --window-size=1300,900 "
                                    "--dump-dom file://" + (dir / "out" / "report_check.html").string() + " 2>/dev/null";
        std::string dom;
        FILE* pipe = popen(command.c_str(), "r");
        char buffer[4096];
        for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) dom.append(buffer, n);
        pclose(pipe);
        EXPECT_NE(dom.find("data-broken-images=\"0\""), std::string::npos) << "chromium found missing images or did not load:\n"
                                                                             << dom.substr(0, 2000);
        EXPECT_NE(dom.find("data-tables-too-wide=\"0\""), std::string::npos) << "a table of the report is wider than 1300 px";
    } else if (std::getenv("FOLDVR_REQUIRE_CHROMIUM") != nullptr) {
        ADD_FAILURE() << "chromium is not installed, but FOLDVR_REQUIRE_CHROMIUM asks for the headless browser check "
                         "(.ci/install-deps installs it)";
    } else {
        std::printf("chromium is not installed: the headless browser check is skipped (docs/evaluation.md)\n");
    }

    // Reproducible: the second run reuses the stored foldings (no fold) and writes the same bytes.
    r = runFoldvr("evaluate " + project + " --out " + (dir / "again").string() + " --frames 4 --no-report");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("folding with and without"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("isometric (SAM-style) baseline"), std::string::npos) << r.output;  // stored too
    EXPECT_EQ(foldvr::test::readFile(dir / "again" / "metrics.json"), text);
    EXPECT_FALSE(fs::exists(dir / "again" / "report.html"));

    // bench fold times both folding methods in one run (the project is baked now).
    r = runFoldvr("bench fold " + project);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* line : {"with FG    k", "without FG k", "isometric with FG", "isometric without FG", "isometric solver"})
        EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;

    // Batch: the same project twice gives two folders of one name and one comparison row each, equal to the above
    // (without the baselines, which --no-baselines leaves out, with their timings.json).
    r = runFoldvr("evaluate " + project + " " + project + " --out " + (dir / "batch").string() + " --frames 4 --no-report --no-baselines");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    nlohmann::json withoutMethods = j;
    withoutMethods.erase("methods");
    EXPECT_EQ(nlohmann::json::parse(foldvr::test::readFile(dir / "batch" / "corridor" / "metrics.json")), withoutMethods);
    EXPECT_EQ(nlohmann::json::parse(foldvr::test::readFile(dir / "batch" / "corridor_2" / "metrics.json")), withoutMethods);
    EXPECT_FALSE(fs::exists(dir / "batch" / "corridor" / "timings.json"));
    const std::string md = foldvr::test::readFile(dir / "batch" / "comparison.md");
    EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 4) << md;  // header, rule, two rows
    const nlohmann::json rows = nlohmann::json::parse(foldvr::test::readFile(dir / "batch" / "comparison.json"));
    ASSERT_EQ(rows["scenes"].size(), 2u);
    EXPECT_EQ(rows["scenes"][0], withoutMethods);
}

// A project that keeps walking length folds isometrically: evaluate compares the paper's mass-spring runs, but the
// project's own folding, which export and walk play, stays its method's.
TEST(CliEvaluate, ALengthKeepingProjectKeepsItsOwnFolding) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = corridorProject(dir / "p");
    nlohmann::json j = nlohmann::json::parse(foldvr::test::readFile(project));
    j["fold"]["keep_walking_length"] = true;
    foldvr::test::writeFile(project, j.dump(2));
    auto r = runFoldvr("evaluate " + project + " --out " + (dir / "out").string() + " --frames 1 --no-report");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("folding the project's own way (isometric)"), std::string::npos) << r.output;
    const nlohmann::json fold = nlohmann::json::parse(foldvr::test::readFile(dir / "p" / "corridor.foldvr.d" / "fold.json"));
    EXPECT_EQ(fold["method"], "isometric");
    // The folding the visitor gets is compared too, as a row of its own, and it is fold.json's folding: the same
    // translation gain as the fold stage measured for the chosen run. Its other run (without FG) follows, then S2C.
    const nlohmann::json metrics = nlohmann::json::parse(foldvr::test::readFile(dir / "out" / "metrics.json"));
    const nlohmann::json& methods = metrics["methods"];
    ASSERT_EQ(methods.size(), 7u) << methods.dump(1);
    EXPECT_EQ(methods[4]["key"], "isometric_walking_fg");
    EXPECT_EQ(methods[5]["key"], "isometric_walking");
    EXPECT_EQ(methods[6]["key"], "s2c");
    const nlohmann::json& chosen = fold["with_feature_guidance"];
    ASSERT_TRUE(chosen.contains("translation_gain_mean"));
    EXPECT_NEAR(methods[4]["translation_gain_mean"].get<double>(), chosen["translation_gain_mean"].get<double>(), 1e-9);
    const nlohmann::json& other = fold["without_feature_guidance"];
    ASSERT_TRUE(other.contains("translation_gain_mean"));
    EXPECT_NEAR(methods[5]["translation_gain_mean"].get<double>(), other["translation_gain_mean"].get<double>(), 1e-9);
    // The isometric baseline (SAM's energy alone) is another folding than the project's.
    EXPECT_NE(methods[3]["translation_gain_mean"].get<double>(), methods[4]["translation_gain_mean"].get<double>());
    // The folding is fresh: export takes it without folding again.
    r = runFoldvr("export " + project + " --out " + (dir / "p.fvrpkg").string() + " --no-check");
    EXPECT_EQ(r.exitCode, 0) << r.output;
}

// `foldvr fold` solves both runs of the project's method, and evaluate compares both: after a fold, evaluate takes
// them instead of folding again, for the mass-spring and for the folding that keeps walking length alike.
TEST(CliEvaluate, EvaluateAfterFoldDoesNotFoldTheProjectsMethodAgain) {
    for (const bool keepsWalkingLength : {false, true}) {
        const fs::path dir = foldvr::test::scratchDir() / (keepsWalkingLength ? "paths" : "floor");
        const std::string project = corridorProject(dir / "p");
        nlohmann::json j = nlohmann::json::parse(foldvr::test::readFile(project));
        j["fold"]["keep_walking_length"] = keepsWalkingLength;
        foldvr::test::writeFile(project, j.dump(2));
        auto r = runFoldvr("bake " + project);
        ASSERT_EQ(r.exitCode, 0) << r.output;
        r = runFoldvr("fold " + project);
        ASSERT_EQ(r.exitCode, 0) << r.output;
        r = runFoldvr("evaluate " + project + " --out " + (dir / "out").string() + " --frames 1 --no-report");
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const std::string announced = keepsWalkingLength ? "the project's own folding (" : "folding with and without feature guidance";
        EXPECT_EQ(r.output.find(announced), std::string::npos) << r.output;
        const nlohmann::json fold = nlohmann::json::parse(foldvr::test::readFile(dir / "p" / "corridor.foldvr.d" / "fold.json"));
        const nlohmann::json metrics = nlohmann::json::parse(foldvr::test::readFile(dir / "out" / "metrics.json"));
        const nlohmann::json& row = metrics["methods"][keepsWalkingLength ? 4 : 0];
        EXPECT_EQ(row["key"], keepsWalkingLength ? "isometric_walking_fg" : "mass_spring_fg");
        EXPECT_NEAR(row["translation_gain_mean"].get<double>(), fold["with_feature_guidance"]["translation_gain_mean"].get<double>(), 1e-9);
    }
}

// evaluate scores six foldings of one M in a row and shares between them the frames that do not depend on the
// folding (docs/evaluation.md "Evaluate and the preview's mapped scene"): the project's own folding, scored fifth,
// after the others' sessions filled the shared frames, must score as `walk` scores it alone. (Here all six
// foldings' redirected scenes have one structure, copies included; the galleries', whose differ, are where sharing
// across structures failed.)
// A U of two 1 m arms 10 m long, 1.3 m apart, on the corridor project's floor: the faces between the arms are near
// both, far apart along M, so homes chosen per frame give them a copy for each arm (8,411 copies).
void writeU(const fs::path& path) {
    std::string obj;
    auto v = [&](double x, double z) { obj += "v " + std::to_string(x) + " -7.5 " + std::to_string(z) + "\n"; };
    for (const double x0 : {30.0, 32.3})
        for (int i = 0; i <= 10; ++i) v(x0, 4 + i), v(x0 + 1, 4 + i);  // arm vertices 1-22, then 23-44
    auto f = [&](int a, int b, int c, int d) {
        obj += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
    };
    for (const int base : {0, 22})
        for (int i = 0; i < 10; ++i) f(base + 2 * i + 1, base + 2 * i + 3, base + 2 * i + 4, base + 2 * i + 2);
    // The bridge at z in [13, 14] between arm A's east edge (31, z) and arm B's west edge (32.3, z).
    f(20, 22, 43, 41);
    foldvr::test::writeFile(path, obj);
}

TEST(CliEvaluate, TheProjectsOwnFoldingScoresAsWalkScoresItAlone) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = corridorProject(dir / "p");
    writeU(dir / "p" / "corridor.obj");  // the project's navigation mesh: a U instead of the L
    nlohmann::json j = nlohmann::json::parse(foldvr::test::readFile(project));
    j["fold"]["keep_walking_length"] = true;
    j["render"]["homes_per_frame"] = true;
    foldvr::test::writeFile(project, j.dump(2));
    auto r = runFoldvr("evaluate " + project + " --out " + (dir / "out").string() + " --frames 4 --size 160x120 --no-report");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = runFoldvr("walk " + project + " --out " + (dir / "walk").string() + " --frames 4 --size 160x120");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json metrics = nlohmann::json::parse(foldvr::test::readFile(dir / "out" / "metrics.json"));
    const nlohmann::json& own = metrics["methods"][4];
    ASSERT_EQ(own["key"], "isometric_walking_fg");
    // walk's visitor.csv: frame, walk_frame, holes, ghosts, cut_off, faded, displaced, ssim, ssim_head_motion.
    std::istringstream csv(foldvr::test::readFile(dir / "walk" / "visitor.csv"));
    std::string line;
    std::getline(csv, line);
    double holes = 0.0, ghosts = 0.0, ssim = 1.0;
    int rows = 0;
    while (std::getline(csv, line)) {
        std::vector<double> v;
        std::istringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');) v.push_back(std::stod(field));
        ASSERT_EQ(v.size(), 9u) << line;
        holes = std::max(holes, v[2]), ghosts = std::max(ghosts, v[3]), ssim = std::min(ssim, v[7]);
        ++rows;
    }
    ASSERT_EQ(rows, 4);
    EXPECT_NEAR(own["visitor"]["holes"]["worst"].get<double>(), holes, 1e-5);
    EXPECT_NEAR(own["visitor"]["ghosts"]["worst"].get<double>(), ghosts, 1e-5);
    EXPECT_NEAR(own["visitor"]["ssim"]["worst"].get<double>(), ssim, 1e-4);
}

TEST(CliEvaluate, UsageErrors) {
    EXPECT_EQ(runFoldvr("evaluate --out x").exitCode, 2);
    EXPECT_EQ(runFoldvr("evaluate " + sample("warehouse.foldvr")).exitCode, 2);  // no --out
    EXPECT_EQ(runFoldvr("evaluate " + sample("warehouse.foldvr") + " --out x --frames 0").exitCode, 2);
    EXPECT_EQ(runFoldvr("evaluate /nonexistent.foldvr --out " + (foldvr::test::scratchDir() / "o").string()).exitCode, 1);
}
