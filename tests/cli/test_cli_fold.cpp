// foldvr fold end to end: a small corridor navigation mesh inside the sample scene, baked coarsely, folded into P.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli/cli_support.h"
#include "cli/corridor_project.h"
#include "foldvr/core/scene/image.h"

namespace fs = std::filesystem;
using foldvr::test::corridorProject;
using foldvr::test::runFoldvr;
using foldvr::test::sample;

TEST(CliFold, RefusesWithoutABake) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = corridorProject(dir, "4x4");
    const auto r = runFoldvr("fold " + project);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("foldvr bake"), std::string::npos) << r.output;
}

TEST(CliFold, FoldsTheCorridorIntoPAndWritesItsResults) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = corridorProject(dir, "4x4");
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    auto r = runFoldvr("fold " + project + " --animate " + (dir / "anim").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("top-50% sensitivity, average"), std::string::npos) << r.output;
    const fs::path results = dir / "corridor.foldvr.d";
    ASSERT_TRUE(fs::exists(results / "folded_navmesh.obj"));
    const nlohmann::json fold = nlohmann::json::parse(foldvr::test::readFile(results / "fold.json"));
    EXPECT_TRUE(fold["with_feature_guidance"]["fitted"].get<bool>());
    EXPECT_TRUE(fold["feature_guidance"].get<bool>());
    // Every mass ends inside the 4 x 4 m space (centred on the corridor's bounds) within the solver's 1 cm margin.
    const nlohmann::json p = nlohmann::json::parse(foldvr::test::readFile(project))["physical_space"];
    const double cx = p["centre"][0], cz = p["centre"][1];
    ASSERT_GT(fold["masses"].size(), 10u);
    for (const auto& m : fold["masses"]) {
        EXPECT_LE(std::abs(m["position"][0].get<double>() - cx), 2.0 + 0.011);
        EXPECT_LE(std::abs(m["position"][1].get<double>() - cz), 2.0 + 0.011);
    }
    EXPECT_TRUE(fs::exists(dir / "anim" / "frame_0000.png"));
    r = runFoldvr("info " + project);
    EXPECT_NE(r.output.find("fold      fresh"), std::string::npos) << r.output;
    r = runFoldvr("render " + project + " --top --folded --size 300x300 --out " + (dir / "plan.png").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(foldvr::readPng((dir / "plan.png").string()).width, 600);  // M beside M'
}

// Springs stop at 5 % of their rest length (1 m quads: 5 cm), more than the diagonal of a 1 cm space plus the
// solver's 1 cm margin: no equilibrium can hold the corridor.
TEST(CliFold, ASpaceTooSmallIsReportedNotHung) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = corridorProject(dir, "0.01x0.01");
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    const auto r = runFoldvr("fold " + project);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("does not fit"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("outside"), std::string::npos) << r.output;
}

// Rows of a CSV file with a header line, as strings.
std::vector<std::vector<std::string>> csvRows(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line);  // the header
    while (std::getline(lines, line)) {
        std::vector<std::string> cells;
        std::istringstream cellsIn(line);
        for (std::string cell; std::getline(cellsIn, cell, ',');) cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}

TEST(CliWalk, TheRigidViewShowsTheConventionalFrameWhereItLooksAlongTheWalk) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = corridorProject(dir, "4x4");
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    ASSERT_EQ(runFoldvr("fold " + project).exitCode, 0);
    auto r = runFoldvr("walk " + project + " --out " + (dir / "rigid").string() + " --frames 24 --size 80x60");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("rendering: rigid view"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("view turn"), std::string::npos) << r.output;
    EXPECT_NE(runFoldvr("info " + project).output.find("rendering: rigid view"), std::string::npos);
    // walk.csv: frame, ..., virtual_yaw_deg (4), ..., view_yaw_deg (9); visitor.csv: frame, walk_frame, holes,
    // ghosts, cut_off, faded, ...
    const auto walk = csvRows(foldvr::test::readFile(dir / "rigid" / "walk.csv"));
    const auto visitor = csvRows(foldvr::test::readFile(dir / "rigid" / "visitor.csv"));
    ASSERT_EQ(visitor.size(), 24u);
    std::vector<double> aligned;  // holes + ghosts of the frames that look along the walk
    for (const auto& v : visitor) {
        EXPECT_EQ(std::stod(v[4]), 0.0) << "nothing is cut off: the whole scene is drawn";
        EXPECT_EQ(std::stod(v[5]), 0.0) << "nor faded";
        const auto& w = walk.at(std::stoul(v[1]));
        const double crab = std::abs(std::remainder(std::stod(w[9]) - std::stod(w[4]), 360.0));
        // A frame turned by the crab shows the scene beside the conventional one's edges; within half a degree (under
        // a pixel of these 80 x 60 frames) only silhouettes move.
        if (crab < 0.5) aligned.push_back(std::stod(v[2]) + std::stod(v[3]));
    }
    ASSERT_GE(aligned.size(), 3u);
    std::sort(aligned.begin(), aligned.end());
    EXPECT_LT(aligned[aligned.size() / 2], 0.01) << "looking along the walk, the frame is the conventional one";
    EXPECT_LT(aligned.back(), 0.025);
    // Off: the mapped rendering, as before the rigid view.
    nlohmann::json file = nlohmann::json::parse(foldvr::test::readFile(project));
    file["render"]["rigid_view"] = false;
    foldvr::test::writeFile(project, file.dump(1));
    r = runFoldvr("walk " + project + " --out " + (dir / "mapped").string() + " --frames 2 --size 64x48");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("rendering: mapped into P"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("view turn"), std::string::npos) << r.output;
    EXPECT_NE(runFoldvr("info " + project).output.find("rendering: mapped into P"), std::string::npos);
}

TEST(CliWalk, WalksTheFoldedCorridorAndRendersRedirectedFrames) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = corridorProject(dir, "4x4");
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    ASSERT_EQ(runFoldvr("fold " + project).exitCode, 0);
    auto r = runFoldvr("walk " + project + " --out " + (dir / "walk").string() + " --frames 3 --size 64x48");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const foldvr::ImageRGBA8 frame = foldvr::readPng((dir / "walk" / "frame_0001.png").string());
    EXPECT_EQ(frame.height, 48);
    EXPECT_GT(frame.width, 3 * 64);  // conventional, refined, global, then the top views
    const std::string csv = foldvr::test::readFile(dir / "walk" / "walk.csv");
    EXPECT_NE(csv.find("physical_yaw_deg"), std::string::npos);
    // 1.2 m/s at 30 fps along a path of about 2 x 16 m: hundreds of frames.
    EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 500);
    // The middle walk runs the corridor's skeleton once: shorter than the covering walk, still a walk.
    r = runFoldvr("walk " + project + " --out " + (dir / "middle").string() + " --frames 2 --size 64x48 --route middle");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string middle = foldvr::test::readFile(dir / "middle" / "walk.csv");
    EXPECT_GT(std::count(middle.begin(), middle.end(), '\n'), 100);
    EXPECT_LT(std::count(middle.begin(), middle.end(), '\n'), std::count(csv.begin(), csv.end(), '\n'));
    EXPECT_EQ(runFoldvr("walk " + project + " --out " + (dir / "x").string() + " --route sideways").exitCode, 2);
    // Steered: the visitor walks the room toward the middle walk, tracked back onto M, and reaches its end.
    r = runFoldvr("walk " + project + " --out " + (dir / "steered").string() + " --frames 2 --size 64x48 --route middle --steer");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("steered: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("of the room's metres with a gain in [0.86, 1.26]"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("the route's end was not reached"), std::string::npos) << r.output;
    const std::string steered = foldvr::test::readFile(dir / "steered" / "walk.csv");
    EXPECT_GT(std::count(steered.begin(), steered.end(), '\n'), 100);

    const nlohmann::json p = nlohmann::json::parse(foldvr::test::readFile(project))["physical_space"];
    const std::string pose = std::to_string(p["centre"][0].get<double>()) + "," + std::to_string(p["centre"][1].get<double>()) + ",0";
    r = runFoldvr("render " + project + " --redirected --physical " + pose + " --size 64x48 --out " + (dir / "r.png").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("-> virtual"), std::string::npos) << r.output;
    EXPECT_EQ(runFoldvr("render " + project + " --redirected --size 64x48 --out x.png").exitCode, 2);  // no --physical

    // The preview's start, as bench preview times it: the rigid view's first frame from a session without the
    // redirected scene (a frame that needed it would throw), then that scene built and the first mapped frame.
    r = runFoldvr("bench preview " + project);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const size_t rigid = r.output.find("first frame, rigid view"), homes = r.output.find("redirect: homes"),
                 mapped = r.output.find("first frame, mapped");
    ASSERT_NE(mapped, std::string::npos) << r.output;
    EXPECT_LT(rigid, homes) << r.output;  // the redirected scene is built after the rigid frame
    EXPECT_LT(homes, mapped) << r.output;
}

TEST(CliFold, IsometricMethodWritesAFoldingOfTheSameFormatInsideP) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = corridorProject(dir, "3x3");
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    EXPECT_EQ(runFoldvr("fold " + project + " --method sam").exitCode, 2);
    EXPECT_EQ(runFoldvr("fold " + project + " --method isometric --animate " + (dir / "a").string()).exitCode, 2);
    const auto r = runFoldvr("fold " + project + " --method isometric");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("isometric (SAM-style re-implementation)"), std::string::npos) << r.output;
    const fs::path results = dir / "corridor.foldvr.d";
    const nlohmann::json fold = nlohmann::json::parse(foldvr::test::readFile(results / "fold.json"));
    EXPECT_EQ(fold["method"], "isometric");
    EXPECT_TRUE(fold["with_feature_guidance"]["fitted"].get<bool>());
    EXPECT_EQ(fold["with_feature_guidance"]["flipped_quads"].size(), 0u);
    // The creases a visitor would slide at, counted on the middle walk (docs/method.md "Creases").
    EXPECT_GE(fold["with_feature_guidance"]["middle_walk_creases_per_100m"].get<double>(), 0.0);
    EXPECT_NE(r.output.find("creases on the middle walk"), std::string::npos) << r.output;
    const nlohmann::json p = nlohmann::json::parse(foldvr::test::readFile(project))["physical_space"];
    const double cx = p["centre"][0], cz = p["centre"][1];
    for (const auto& m : fold["masses"]) {
        EXPECT_LE(std::abs(m["position"][0].get<double>() - cx), 1.5);
        EXPECT_LE(std::abs(m["position"][1].get<double>() - cz), 1.5);
    }
    // The rest of the pipeline reads it like a mass-spring folding.
    const auto render = runFoldvr("render " + project + " --top --folded --size 200x200 --out " + (dir / "plan.png").string());
    EXPECT_EQ(render.exitCode, 0) << render.output;
}

TEST(CliSimulate, SteerToCenterReportsResetsAndDrawsTheTrajectory) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = corridorProject(dir, "3x3");
    EXPECT_EQ(runFoldvr("simulate " + project + " --method rdw").exitCode, 2);
    const auto r = runFoldvr("simulate " + project + " --method s2c --out " + (dir / "s2c").string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("resets per 100 m"), std::string::npos) << r.output;
    const nlohmann::json j = nlohmann::json::parse(foldvr::test::readFile(dir / "s2c" / "s2c.json"));
    EXPECT_GT(j["resets"].get<int>(), 0);  // a 16 m corridor, out and back, in a 3 m room
    EXPECT_LE(j["max_outside_m"].get<double>(), 0.5);
    EXPECT_EQ(foldvr::readPng((dir / "s2c" / "s2c_trajectory.png").string()).width, 720);
}
