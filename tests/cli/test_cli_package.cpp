// Export and play (docs/integration.md): a package plays the walkthrough of the project it came from, maps its
// vertices as the project does, refuses a stale project, a scene it was not made for and a damaged file, and the C
// example runs on it with the runtime alone.
#include <cmath>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_support.h"
#include "cli/corridor_project.h"
#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/redirection/redirection_inputs.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/core/scene/image.h"
#include "foldvr/runtime/loaded_package.h"
#include "foldvr_runtime.h"

namespace fs = std::filesystem;
using foldvr::test::corridorProject;
using foldvr::test::runFoldvr;

namespace foldvr {
namespace {

// The redirected scene as `foldvr walk` builds it from the project's derived results.
RedirectedScene projectRedirectedScene(const std::string& projectPath, Context& context) {
    const Project project = loadProject(projectPath);
    const RedirectionInputs in = loadRedirectionInputs(project, context);
    return buildRedirectedScene(in.scene, *in.navmesh, *in.map, in.atlas, in.featureMap.map, project.render, context);
}

double maxChannelDifference(const ImageRGBA8& a, const ImageRGBA8& b) {
    if (a.width != b.width || a.height != b.height) return 1e9;
    int worst = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    return worst;
}

// The largest translation gain (virtual / physical) of the package's folding over its quads' edges and
// diagonals: what one physical step may be multiplied by.
double largestQuadGain(const LoadedPackage& loaded) {
    const QuadMesh& mesh = loaded.mesh();
    const std::vector<glm::dvec2>& folded = loaded.package().foldedVertices;
    double worst = 1.0;
    for (size_t q = 0; q < mesh.quadCount(); ++q) {
        const auto v = mesh.quads()[q];
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j) {
                const double physical = glm::length(folded[size_t(v[i])] - folded[size_t(v[j])]);
                const double virt = glm::length(mesh.vertices()[size_t(v[i])] - mesh.vertices()[size_t(v[j])]);
                if (physical > 1e-9) worst = std::max(worst, virt / physical);
            }
    }
    return worst;
}

// Through the C API alone: the walk's own physical poses give back its virtual poses, and a lawn-mower walk of
// over 100 m through the room never moves the user by more than a step times the largest gain plus 5 cm.
void checkTrackingThroughTheCApi(const std::string& package, const fs::path& walkCsv) {
    foldvr_package* p = nullptr;
    ASSERT_EQ(foldvr_package_open(package.c_str(), &p), FOLDVR_OK) << foldvr_last_error();
    std::vector<std::vector<double>> rows;
    std::istringstream csv(test::readFile(walkCsv));
    std::string line;
    std::getline(csv, line);  // header
    while (std::getline(csv, line)) {
        std::vector<double> row;
        std::istringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
        rows.push_back(row);
    }
    ASSERT_GT(rows.size(), 100u);
    foldvr_tracker* tracker = nullptr;
    ASSERT_EQ(foldvr_tracker_create(p, int(rows[0][8]), &tracker), FOLDVR_OK);
    double worstWalk = 0.0;
    for (const std::vector<double>& row : rows) {
        const float physical[2] = {float(row[5]), float(row[6])};
        foldvr_tracked_pose pose;
        ASSERT_EQ(foldvr_tracker_update(tracker, physical, float(row[7]), &pose), FOLDVR_OK);
        const double off = std::hypot(pose.virtual_xz[0] - row[2], pose.virtual_xz[1] - row[3]);
        if (off > 0.01 && worstWalk <= 0.01)
            ADD_FAILURE() << "frame " << row[0] << ": walk quad " << row[8] << " virtual (" << row[2] << ", " << row[3]
                          << "), tracked quad " << pose.quad << " (" << pose.virtual_xz[0] << ", " << pose.virtual_xz[1]
                          << ") on mesh " << pose.on_mesh;
        worstWalk = std::max(worstWalk, off);
    }
    EXPECT_LE(worstWalk, 0.01) << "the tracker strays from the walk's virtual poses";
    foldvr_tracker_destroy(tracker);

    foldvr_render_parameters r;
    ASSERT_EQ(foldvr_package_render_parameters(p, &r), FOLDVR_OK);
    const glm::dvec2 c0(r.space_xz[0], r.space_xz[1]), c1(r.space_xz[2], r.space_xz[3]), c3(r.space_xz[6], r.space_xz[7]);
    const auto at = [&](double u, double v) { return c0 + u * (c1 - c0) + v * (c3 - c0); };
    const double gain = largestQuadGain(LoadedPackage::open(package));
    ASSERT_EQ(foldvr_tracker_create(p, int(rows[0][8]), &tracker), FOLDVR_OK);
    double walked = 0.0, worstExcess = -1e9;
    glm::dvec2 last(0.0), lastVirtual(0.0);
    bool first = true;
    constexpr double kStep = 0.04;  // metres: a head pose at 30 Hz at 1.2 m/s
    for (int pass = 0; pass < 3 && walked < 100.0 + 1e-9; ++pass)
        for (int row = 0; row < 10; ++row) {
            const double v = 0.05 + 0.9 * row / 9.0;
            const int steps = int(std::ceil(0.9 * glm::length(c1 - c0) / kStep));
            for (int k = 0; k <= steps; ++k) {
                const double u = 0.05 + 0.9 * ((row + pass) % 2 == 0 ? k : steps - k) / double(steps);
                const glm::dvec2 physical = at(u, v);
                const float xz[2] = {float(physical.x), float(physical.y)};
                foldvr_tracked_pose pose;
                ASSERT_EQ(foldvr_tracker_update(tracker, xz, 0.0f, &pose), FOLDVR_OK);
                const glm::dvec2 virt(pose.virtual_xz[0], pose.virtual_xz[1]);
                if (!first) {
                    const double d = glm::length(physical - last);
                    walked += d;
                    const double excess = glm::length(virt - lastVirtual) - (d * gain + 0.05);
                    if (excess > 0.0 && worstExcess <= 0.0)
                        ADD_FAILURE() << "after " << walked << " m: physical (" << physical.x << ", " << physical.y << ") quad " << pose.quad
                                      << " on mesh " << pose.on_mesh << " moved " << glm::length(virt - lastVirtual) << " m for " << d;
                    worstExcess = std::max(worstExcess, excess);
                }
                first = false;
                last = physical;
                lastVirtual = virt;
            }
        }
    EXPECT_GE(walked, 100.0);
    EXPECT_LE(worstExcess, 0.0) << "a step jumped (largest quad gain " << gain << ")";
    foldvr_tracker_destroy(tracker);
    foldvr_package_close(p);
}

TEST(CliPackage, ExportThenPlayReproducesTheWalkAndItsMappedVertices) {
    const fs::path dir = test::scratchDir();
    const std::string project = corridorProject(dir, "4x4");
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    ASSERT_EQ(runFoldvr("fold " + project).exitCode, 0);
    auto r = runFoldvr("walk " + project + " --out " + (dir / "walk").string() + " --frames 3 --size 64x48");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string package = (dir / "corridor.fvrpkg").string();
    r = runFoldvr("export " + project + " --out " + package);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("exported"), std::string::npos) << r.output;
    // The export plays the package's walk and says what the visitor sees (a missed goal warns, never fails).
    EXPECT_NE(r.output.find("the package's walk, 12 frames at draw radius"), std::string::npos) << r.output;
    // And how a visitor steering along its middle walk fares per metre of the room: this corridor is shrunk into P
    // (mass-spring, gain about 2), so the walking goal is missed, with a warning.
    EXPECT_NE(r.output.find("a visitor steering along the middle walk: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the visitor's walk misses the goal"), std::string::npos) << r.output;

    // The package alone (and the scene's geometry) plays the same walkthrough.
    r = runFoldvr("play " + package + " --scene " + test::sample("scene.gltf") + " --out " + (dir / "play").string() +
                  " --frames 3 --size 64x48");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(test::readFile(dir / "play" / "walk.csv"), test::readFile(dir / "walk" / "walk.csv"));
    for (const char* frame : {"frame_0000.png", "frame_0001.png", "frame_0002.png"})
        EXPECT_LE(maxChannelDifference(readPng((dir / "play" / frame).string()), readPng((dir / "walk" / frame).string())), 2) << frame;

    // Mapped vertices: the package's redirected scene, and the runtime's per-vertex preparation, match the project's.
    RecordingContext context;
    const RedirectedScene fromProject = projectRedirectedScene(project, context);
    const LoadedPackage loaded = LoadedPackage::open(package);
    const Scene scene = loadGltf(test::sample("scene.gltf"), context);
    const RedirectedScene fromPackage =
        buildRedirectedScene(scene, loaded.mesh(), loaded.map(), loaded.package().featureBuffer, loaded.render(), context);
    ASSERT_EQ(fromPackage.vertices.size(), fromProject.vertices.size());
    ASSERT_GT(fromProject.vertices.size(), 1000u);
    double worst = 0.0;
    for (size_t i = 0; i < fromProject.vertices.size(); ++i) {
        const RedirectedVertex &a = fromProject.vertices[i], &b = fromPackage.vertices[i];
        worst = std::max({worst, double(glm::length(a.mapped - b.mapped)), double(glm::length(a.localMaxMapped - b.localMaxMapped)),
                          double(glm::length(a.jacobian - b.jacobian))});
    }
    EXPECT_LE(worst, 1e-5);
    double worstPrepared = 0.0;
    for (const RedirectedBatch& batch : fromProject.batches)
        for (std::uint32_t i = batch.firstVertex; i < batch.firstVertex + batch.vertexCount; i += 7) {
            const RedirectedVertex& a = fromProject.vertices[i];
            const RedirectedVertex b = loaded.prepareVertex(a.position, a.uv, batch.homeQuad);
            worstPrepared = std::max({worstPrepared, double(glm::length(a.mapped - b.mapped)),
                                      double(glm::length(a.localMaxMapped - b.localMaxMapped)), double(glm::length(a.jacobian - b.jacobian))});
        }
    EXPECT_LE(worstPrepared, 1e-5);

    // The manifest names the format, the units and every input's fingerprint.
    const nlohmann::json manifest = nlohmann::json::parse(loaded.package().manifest);
    EXPECT_EQ(manifest["format_version"], kPackageFormatVersion);
    EXPECT_EQ(manifest["units"], "metres");
    EXPECT_EQ(manifest["inputs"]["scene"]["fingerprint"], sceneFingerprint(test::sample("scene.gltf")));
    EXPECT_EQ(manifest["parameters"]["render"]["s_max"], loadProject(project).render.sMax);

    // The C example plays it with the runtime library alone.
    r = test::runCommand(std::string(FOLDVR_MINIMAL_PLAYER) + " " + package);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("frame 9: physical"), std::string::npos) << r.output;
    // Tracking round trip on a locally injective folding: where M' folds over itself (the mass-spring's flipped
    // quads at a crease) a physical point has two virtual positions, and no tracker can tell which was walked.
    ASSERT_EQ(runFoldvr("fold " + project + " --method isometric").exitCode, 0);
    r = runFoldvr("walk " + project + " --out " + (dir / "walk_iso").string() + " --frames 1 --size 32x24");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = runFoldvr("export " + project + " --out " + (dir / "iso.fvrpkg").string() + " --no-check");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("the package's walk"), std::string::npos) << r.output;
    checkTrackingThroughTheCApi((dir / "iso.fvrpkg").string(), dir / "walk_iso" / "walk.csv");
    const auto symbols = test::runCommand("nm -C " + std::string(FOLDVR_MINIMAL_PLAYER));
    ASSERT_EQ(symbols.exitCode, 0) << "nm is part of binutils";
    for (const char* library : {"OpenMesh::", "CGAL::", "cv::", "ImGui", "tinygltf::", "nlohmann::"})
        EXPECT_EQ(symbols.output.find(library), std::string::npos) << library << " is linked into the C example";

    // A scene it was not exported from, and damaged packages, are refused with a message; nothing crashes.
    r = runFoldvr("play " + package + " --scene " + test::dataPath("gltf/two_cubes_and_triangle.gltf").string() + " --out " +
                  (dir / "other").string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("is not the scene " + package + " was exported from"), std::string::npos) << r.output;
    const std::string bytes = test::readFile(package);
    test::writeFile(dir / "cut.fvrpkg", bytes.substr(0, bytes.size() - 1000));
    r = runFoldvr("play " + (dir / "cut.fvrpkg").string() + " --scene " + test::sample("scene.gltf") + " --out " + (dir / "cut").string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("cut.fvrpkg"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
    std::string flipped = bytes;
    flipped[bytes.size() / 2] = char(flipped[bytes.size() / 2] ^ 1);
    test::writeFile(dir / "flipped.fvrpkg", flipped);
    r = runFoldvr("play " + (dir / "flipped.fvrpkg").string() + " --scene " + test::sample("scene.gltf") + " --out " + (dir / "f").string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("checksum does not match"), std::string::npos) << r.output;
}

TEST(CliPackage, ExportRefusesStaleResultsAndUpdatesThemOnRequest) {
    const fs::path dir = test::scratchDir();
    const std::string project = corridorProject(dir, "4x4");
    const std::string package = (dir / "p.fvrpkg").string();
    auto r = runFoldvr("export " + project + " --out " + package);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("run foldvr bake"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(package));
    ASSERT_EQ(runFoldvr("bake " + project).exitCode, 0);
    r = runFoldvr("export " + project + " --out " + package);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("run foldvr fold"), std::string::npos) << r.output;
    r = runFoldvr("export " + project + " --update --out " + package);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(package));
    // A changed fold parameter makes the folding stale again: refused, the package on disk stays as it was.
    nlohmann::json j = nlohmann::json::parse(test::readFile(project));
    j["fold"]["boundary_gain"] = j["fold"]["boundary_gain"].get<double>() + 1.0;
    test::writeFile(project, j.dump(2));
    const std::string before = test::readFile(package);
    r = runFoldvr("export " + project + " --out " + package);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("stale folding"), std::string::npos) << r.output;
    EXPECT_EQ(test::readFile(package), before);
}

}  // namespace
}  // namespace foldvr
